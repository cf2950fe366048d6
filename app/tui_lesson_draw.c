/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* tui_lesson_draw.c - drawing the lesson screen from the state tui_lesson.c keeps:
 * header, text pane, scene pane with the step's parameters, live readouts, status
 * line and footer.  Nothing here changes the state (docs/style.md: x_draw takes a
 * const struct app). */
#include "tui.h"

#include <stdio.h>
#include <string.h>

#include "curses_compat.h"

/* --- draw ---------------------------------------------------------------------------- */

static void draw_header(const struct app *a)
{
    const struct lesson *l = tui_lesson_cur(a);
    move(0, 0);
    attrset(tui_ui_attr(a, UI_HEADER));
    for (int i = 0; i < a->cols; i++)
        addch(' ');
    char title[256], line[320], right[64];
    lesson_markup(l->title, a->unicode, title, sizeof title);
    snprintf(line, sizeof line, "Lesson %d: %s", l->number, title);
    snprintf(right, sizeof right, "step %d of %zu", a->les.step + 1, l->nsteps);
    int rw = (int)strlen(right);
    tui_put(0, 1, a->cols - rw - 3, line, tui_ui_attr(a, UI_HEADER), tui_ui_attr(a, UI_HEADER));
    tui_put(0, a->cols - rw - 1, rw, right, tui_ui_attr(a, UI_HEADER), 0);
}

static int style_attr(const struct app *a, enum tline_style s)
{
    switch (s) {
    case TL_TITLE: return tui_ui_attr(a, UI_TITLE);
    case TL_HEAD: return A_BOLD | A_UNDERLINE;
    case TL_HINT: return tui_ui_attr(a, UI_DIM);
    case TL_GOOD: return tui_ui_attr(a, UI_GOOD);
    case TL_BAD: return tui_ui_attr(a, UI_BAD);
    case TL_CHOICE_SEL: return tui_ui_attr(a, UI_FOCUS);
    default: return A_NORMAL;
    }
}

static void draw_text(const struct app *a)
{
    const struct rect *r = &a->les.layout.text;
    for (int i = 0; i < r->h && a->les.scroll + i < (int)a->les.ntlines; i++) {
        const struct tline *t = &a->les.tlines[a->les.scroll + i];
        int at = style_attr(a, t->style);
        tui_put(r->y + i, r->x, r->w, t->text, at, at | A_BOLD);
    }
    /* the divider between text and scene, with a mark where there is more */
    attrset(tui_ui_attr(a, UI_DIM));
    for (int y = r->y; y < r->y + r->h; y++)
        mvaddstr(y, r->x + r->w + 1, a->unicode ? "│" : "|");
    attrset(A_NORMAL);
    if (a->les.scroll > 0)
        tui_put(r->y, r->x + r->w + 1, 1, a->unicode ? "▲" : "^", tui_ui_attr(a, UI_GOOD), 0);
    if (a->les.scroll + r->h < (int)a->les.ntlines)
        tui_put(r->y + r->h - 1, r->x + r->w + 1, 1, a->unicode ? "▼" : "v",
                tui_ui_attr(a, UI_GOOD), 0);
}

/* The scene pane's title: the figure, a live run's steer and time, or the ruler's case. */
static void scene_title(const struct app *a, const struct lesson_step *st, char *title, size_t size)
{
    snprintf(title, size, "%s%s%s", st->scene->book_figure ? st->scene->book_figure : "",
             st->scene->book_figure ? ": " : "", st->scene->title);
    if (st->has_live && a->les.live.ok) {
        const struct tui_live *lv = &a->les.live;
        int n = snprintf(title, size, "Step steer %.1f%s, %.0f km/h", lv->setup.steer_deg,
                         a->unicode ? "°" : " deg", lv->setup.speed_kmh);
        if (lv->shown < st->live.nplots && n > 0 && (size_t)n < size)
            n += snprintf(title + n, size - (size_t)n, ": %zu of %zu plots (taller terminal: all)",
                          lv->shown, st->live.nplots);
        if (n > 0 && (size_t)n < size) /* the time of the numbers shown */
            snprintf(title + n, size - (size_t)n, ", t = %.2f s", lv->t);
    } else if (st->measure && a->les.ruler.frames_ok) {
        const struct tui_ruler *ru = &a->les.ruler;
        const struct measure_frame *f = &ru->frames.f[ru->panel];
        snprintf(title, size, "%s case %d of %zu, scale 1:%g%s",
                 st->scene->book_figure ? st->scene->book_figure : "Exercise 9.9.1", ru->panel + 1,
                 ru->frames.n, 1000 / f->mm_per_m, ru->on ? "" : ", m: ruler");
    }
}

static void draw_canvas(const struct app *a)
{
    const struct rect *r = &a->les.layout.scene;
    const struct lesson_step *st = tui_lesson_cur_step(a);
    char title[256];
    scene_title(a, st, title, sizeof title);
    if (tui_text_width(title) > r->w && r->w > 1) { /* a narrow pane: cut, and say so */
        int n = tui_put(r->y, r->x, r->w - 1, title, tui_ui_attr(a, UI_DIM), 0);
        tui_put(r->y, r->x + n, 1, a->unicode ? "…" : "~", tui_ui_attr(a, UI_DIM), 0);
    } else {
        tui_put(r->y, r->x, r->w, title, tui_ui_attr(a, UI_DIM), 0);
    }
    if (a->les.scene_error[0]) {
        tui_put(r->y + 2, r->x, r->w, a->les.scene_error, tui_ui_attr(a, UI_BAD), 0);
        return;
    }
    if (tui_graphics_on(a))
        return; /* the picture goes there after the refresh (app/tui_graphics.c) */
    const struct canvas *c = &a->les.canvas;
    char run[4096];
    for (int y = 0; y < c->rows; y++) {
        int x = 0;
        while (x < c->cols) {
            int attr =
                tui_role_attr(a, canvas_role(c, x, y)) | (canvas_is_bold(c, x, y) ? A_BOLD : 0);
            int x0 = x;
            size_t n = 0;
            /* one run of cells with the same attributes: one call to curses */
            while (x < c->cols) {
                int at =
                    tui_role_attr(a, canvas_role(c, x, y)) | (canvas_is_bold(c, x, y) ? A_BOLD : 0);
                char g[16];
                canvas_glyph(c, x, y, g);
                bool blank = g[0] == ' ' && !g[1];
                if (at != attr && !blank)
                    break;
                size_t gl = strlen(g);
                if (n + gl + 1 > sizeof run)
                    break;
                memcpy(run + n, g, gl);
                n += gl;
                x++;
            }
            run[n] = '\0';
            attrset(attr);
            mvaddstr(r->y + 1 + y, r->x + x0, run);
        }
    }
    attrset(A_NORMAL);
}

/* The names of a coded parameter's choices from lo to hi, comma-separated. */
static void choice_names(const char *key, double lo, double hi, bool unicode, char *buf,
                         size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (double v = lo; v <= hi + 1e-9 && n + 1 < size; v += 1) {
        const char *name = readout_value_name(key, v, unicode);
        if (name)
            n += (size_t)snprintf(buf + n, size - n, "%s%s", n ? ", " : "", name);
    }
}

static void draw_controls(const struct app *a)
{
    const struct rect *r = &a->les.layout.controls;
    const struct lesson_step *st = tui_lesson_cur_step(a);
    for (size_t i = 0; i < st->nadjust && (int)i < r->h; i++) {
        const struct lesson_adjust *ad = &st->adjust[i];
        const struct fig_param_spec *sp = &st->scene->params[ad->param];
        char name[32], val[48], lo[48], hi[48], line[256], keys[32] = "";
        if (ad->label[0]) /* the lesson's own name for it */
            lesson_markup(ad->label, a->unicode, name, sizeof name);
        else
            tui_param_label(sp->key, a->unicode, name, sizeof name);
        tui_value_text(a->les.values[ad->param], sp->unit, a->unicode, val, sizeof val);
        tui_value_text(ad->min, "", a->unicode, lo, sizeof lo);
        tui_value_text(ad->max, sp->unit, a->unicode, hi, sizeof hi);
        const char *vn = readout_value_name(sp->key, a->les.values[ad->param], a->unicode),
                   *ln = readout_value_name(sp->key, ad->min, a->unicode),
                   *hn = readout_value_name(sp->key, ad->max, a->unicode);
        bool named = vn && ln && hn;
        char range[160];
        snprintf(range, sizeof range, "%s to %s", lo, hi);
        if (named) { /* a coded value: its name, and the choices by name */
            snprintf(val, sizeof val, "%s", vn);
            choice_names(sp->key, ad->min, ad->max, a->unicode, range, sizeof range);
        }
        if (ad->key_dec)
            snprintf(keys, sizeof keys, "  keys %c %c", ad->key_dec, ad->key_inc);
        bool focus = (int)i == a->les.focus;
        int npad = 1 - tui_text_width(name), vpad = named ? 0 : 7 - tui_text_width(val);
        snprintf(line, sizeof line, "%s %s%*s = %*s%s   (%s)%s",
                 focus ? (a->unicode ? "▸" : ">") : " ", name, npad > 0 ? npad : 0, "",
                 vpad > 0 ? vpad : 0, "", val, range, keys);
        if (tui_text_width(line) > r->w) /* a narrow pane: the keys matter more than the range */
            snprintf(line, sizeof line, "%s %s = %s%s", focus ? (a->unicode ? "▸" : ">") : " ",
                     name, val, keys);
        tui_put(r->y + (int)i, r->x, r->w, line, focus ? tui_ui_attr(a, UI_FOCUS) : (int)A_NORMAL,
                0);
    }
}

static void draw_readouts(const struct app *a)
{
    const struct rect *r = &a->les.layout.readouts;
    if (!a->les.nreadouts || r->h <= 0)
        return;
    attrset(tui_ui_attr(a, UI_DIM));
    move(r->y - 1, 0);
    for (int i = 0; i < a->cols - 1; i++)
        addstr(a->unicode ? "─" : "-");
    attrset(A_NORMAL);
    tui_put(r->y - 1, 2, 20, " live numbers ", tui_ui_attr(a, UI_DIM), 0);
    for (size_t i = 0; i < a->les.nreadouts && i < a->les.layout.nreadout; i++) {
        const struct readout_text *t = &a->les.readouts[i];
        const struct rect *at = &a->les.layout.readout[i];
        for (int k = 0; k < t->nlines && k < at->h; k++)
            tui_put(at->y + k, at->x, at->w, t->lines[k],
                    k == 0 ? tui_ui_attr(a, UI_TITLE) : (int)A_NORMAL, 0);
    }
}

static void draw_status(const struct app *a)
{
    const struct rect *r = &a->les.layout.status;
    const struct lesson_question *q = &tui_lesson_cur_step(a)->question;
    if (a->les.input_active && q->kind == LESSON_Q_NUMBER) {
        char line[256];
        snprintf(line, sizeof line, "Your answer%s%s%s: %s", q->unit[0] ? " (in " : "", q->unit,
                 q->unit[0] ? ")" : "", a->les.input);
        int w = tui_put(r->y, 1, r->w - 2, line, A_BOLD, A_BOLD);
        tui_put(r->y, 1 + w, 1, "_", A_BLINK | A_BOLD, 0);
        snprintf(line, sizeof line, "%s checks, %s cancels", tui_key_label(ACT_ENTER, VIEW_ANSWER),
                 tui_key_label(ACT_BACK, VIEW_ANSWER));
        tui_put(r->y, 1 + w + 3, r->w - w - 5, line, tui_ui_attr(a, UI_DIM), 0);
    } else if (a->les.input_active) {
        char line[128];
        snprintf(line, sizeof line, "Choose with %s/%s or 1-9, then %s; %s cancels.",
                 tui_key_label(ACT_UP, VIEW_CHOICE), tui_key_label(ACT_DOWN, VIEW_CHOICE),
                 tui_key_label(ACT_ENTER, VIEW_CHOICE), tui_key_label(ACT_BACK, VIEW_CHOICE));
        tui_put(r->y, 1, r->w - 2, line, A_BOLD, 0);
    } else if (a->status[0]) {
        tui_put(r->y, 1, r->w - 2, a->status, tui_ui_attr(a, UI_BAD), 0);
    } else if (a->les.scroll + a->les.layout.text.h < (int)a->les.ntlines) {
        tui_put(r->y, 1, r->w - 2,
                a->unicode ? "More text below: ↓ or j scrolls, PgDn a page."
                           : "More text below: Down or j scrolls, PgDn a page.",
                tui_ui_attr(a, UI_DIM), 0);
    }
}

void tui_lesson_draw(const struct app *a)
{
    draw_header(a);
    draw_text(a);
    draw_canvas(a);
    if (!tui_graphics_on(a)) /* else the ruler is drawn into the picture */
        tui_measure_draw(a);
    draw_controls(a);
    draw_readouts(a);
    draw_status(a);
    tui_footer_view(a, a->les.ruler.on ? VIEW_MEASURE : VIEW_LESSON,
                    tui_step_features(tui_lesson_cur_step(a)));
}

unsigned tui_step_features(const struct lesson_step *st)
{
    bool q = st->question.kind != LESSON_Q_NONE;
    return (q ? FOOT_QUESTION : 0u) | (q && st->question.hint ? FOOT_HINT : 0u) |
           (st->measure ? FOOT_RULER : 0u) | (st->nadjust ? FOOT_ADJUST : 0u) |
           (st->nadjust > 1 ? FOOT_ADJUST2 : 0u) | (st->has_live ? FOOT_LIVE : 0u);
}
