/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* tui_help.c - the help screen: every key of the action table (app/tui_keys.c)
 * for the view it was opened from, the step's own keys, the answer forms, the
 * chapter's symbols and the mouse.  Nothing is written here by hand that the
 * table knows. */
#include "tui.h"

#include <stdio.h>
#include <string.h>

#include "curses_compat.h"
#include "textwidth.h"

/* The help is laid out on a page of HELP_ROWS rows and shown from row help.top
 * on: a short terminal scrolls it (↓ ↑ PgDn PgUp) instead of losing its end. */
#define HELP_ROWS 200
static int help_bottom; /* the last page row drawn by the latest tui_help_draw */

static void hput(const struct app *a, int y, int x, int w, const char *text, int attr, int flags)
{
    if (y > help_bottom)
        help_bottom = y;
    int row = y - a->help.top;
    if (row >= 1 && row < a->rows - 1)
        tui_put(row, x, w, text, attr, flags);
}

int tui_help_max_top(const struct app *a)
{
    int m = help_bottom + 2 - (a->rows - 1);
    return m > 0 ? m : 0;
}

/* Whether a lesson key does something in the step the help was opened from: the
 * ruler's key only where there is a ruler, the run's keys only in a live run (a
 * step without them may give those letters to one of its values).  From the menu
 * every key is listed. */
static bool in_this_step(const struct app *a, enum action act)
{
    if (a->help.from != VIEW_LESSON || !a->set || a->les.idx < 0)
        return true;
    unsigned has = tui_step_features(tui_lesson_cur_step(a));
    if (act == ACT_MEASURE)
        return has & FOOT_RULER;
    if (act >= ACT_RUN_RESTART && act <= ACT_RUN_SLOW)
        return has & FOOT_LIVE;
    return true;
}

/* One section of the help, generated from the key table, in a column: the
 * actions lo .. hi-1 of a view. */
static void help_section(const struct app *a, int *y, int x, int w, const char *title, enum view v,
                         int lo, int hi)
{
    hput(a, (*y)++, x, w, title, tui_ui_attr(a, UI_TITLE), 0);
    for (int act = lo; act < hi && *y < HELP_ROWS - 1; act++) {
        char keys[96];
        if (v == VIEW_LESSON && !in_this_step(a, (enum action)act))
            continue;
        if (!tui_help_keys((enum action)act, v, " ", keys, sizeof keys))
            continue;
        hput(a, *y, x + 2, 14, keys, A_BOLD, 0);
        hput(a, (*y)++, x + 17, w - 17, tui_action_words((enum action)act, v), A_NORMAL, 0);
    }
    (*y)++;
}

/* The chapter's symbols as the lessons use them (light markup, lesson.h), for the
 * glossary of the help screen. */
static const struct {
    const char *symbol, *meaning;
} glossary[] = {
    {"P", "contact point of a tyre on the road"},
    {"C", "instantaneous centre of a wheel carrier"},
    {"b", "height of C above the road"},
    {"Q, Q_i", "no-roll centre: line P-C meets the centre line"},
    {"q, q_i", "height of Q_i (and of M_i) above the road"},
    {"M_i", "track invariant point: the body point at Q_i at rest"},
    {"T_i, B_i", "body points above / below M_i on the centre line"},
    {"z\\_R", "height of the body point rolled about"},
    {"Q\\_z", "centre of a roll plus a lift (jacking)"},
    {"M", "vehicle invariant point, on M_2-M_1 below G"},
    {"d", "height of M above the road"},
    {"H", "h \\minus d: from M up to G"},
    {"O_1", "road point below M, origin of S_1"},
    {"a\\_y of M", "\\dot{v} + u r, eq. (9.18)"},
    {"a\\_y of G", "(\\dot{v} + u r) \\minus H \\ddot{\\phi}: m a\\_y = Y (9.40)"},
};

/* A meaning wider than the column goes on under itself, at word breaks. */
static void glossary_meaning(const struct app *a, const char *m, int *y, int last, int x, int w)
{
    while (*m && *y < last) {
        size_t cut = strlen(m);
        while (textwidth(m, cut) > w) {
            size_t sp = cut;
            while (sp > 0 && m[sp - 1] != ' ')
                sp--;
            if (sp == 0)
                break;
            cut = sp - 1;
        }
        char part[160];
        snprintf(part, sizeof part, "%.*s", (int)cut, m);
        hput(a, (*y)++, x, w, part, A_NORMAL, 0);
        m += cut;
        while (*m == ' ')
            m++;
    }
}

/* As many glossary rows as fit from *y down in a column x..x+w. */
static void help_glossary(const struct app *a, int *y, int x, int w)
{
    if (*y >= HELP_ROWS - 3)
        return;
    hput(a, (*y)++, x, w, "Symbols", tui_ui_attr(a, UI_TITLE), 0);
    size_t n = sizeof glossary / sizeof glossary[0], i;
    int last = HELP_ROWS - 3; /* the row kept for "more" */
    for (i = 0; i < n && *y < last; i++) {
        char sym[64], mean[160];
        lesson_markup(glossary[i].symbol, a->unicode, sym, sizeof sym);
        lesson_markup(glossary[i].meaning, a->unicode, mean, sizeof mean);
        int mw = w - 12 > 8 ? w - 12 : 8, need = (tui_text_width(mean) + mw - 1) / mw;
        if (*y + need > last && i + 1 < n) /* (word breaks may take a row more: rare) */
            break;
        hput(a, *y, x + 2, 10, sym, A_BOLD, 0);
        glossary_meaning(a, mean, y, last, x + 12, w - 12);
    }
    if (i < n) { /* say there is more */
        hput(a, (*y)++, x + 2, w - 2, "(more symbols in a taller terminal)", tui_ui_attr(a, UI_DIM),
             0);
        return;
    }
    (*y)++;
}

/* One row of keys and words at (y, x) of a column reaching the screen's edge. */
static void help_row(const struct app *a, int y, int x, const char *keys, const char *words)
{
    hput(a, y, x + 2, 14, keys, A_BOLD, 0);
    hput(a, y, x + 17, a->cols - x - 18, words, A_NORMAL, 0);
}

/* The keys of a few actions side by side (", . < >"). */
static void keys_of(const enum action *acts, size_t n, char *buf, size_t size)
{
    buf[0] = '\0';
    for (size_t i = 0; i < n; i++) {
        size_t len = strlen(buf);
        if (len && len + 1 < size)
            buf[len++] = ' ';
        tui_help_keys(acts[i], VIEW_LESSON, " ", buf + len, size - len);
    }
}

/* The step's own value keys, and a live run's time keys in short. */
static void help_step(const struct app *a, int *yr, int xr, int w)
{
    const struct lesson_step *st = &a->set->lessons[a->les.idx].steps[a->les.step];
    bool any = false;
    for (size_t i = 0; i < st->nadjust; i++)
        any |= st->adjust[i].key_dec != 0;
    if (any) {
        hput(a, (*yr)++, xr, w, "In this step", tui_ui_attr(a, UI_TITLE), 0);
        for (size_t i = 0; i < st->nadjust && *yr < HELP_ROWS - 2; i++) {
            const struct lesson_adjust *ad = &st->adjust[i];
            if (!ad->key_dec)
                continue;
            char k[16], words[128], lab[32] = "";
            snprintf(k, sizeof k, "%c %c", ad->key_dec, ad->key_inc);
            if (ad->label[0])
                lesson_markup(ad->label, a->unicode, lab, sizeof lab);
            snprintf(words, sizeof words, "lower / raise %s",
                     lab[0] ? lab : st->scene->params[ad->param].key);
            help_row(a, (*yr)++, xr, k, words);
        }
        (*yr)++;
    }
    if (st->has_live && *yr < HELP_ROWS - 5) { /* the time keys, short, for a short screen */
        static const enum action steps[] = {ACT_RUN_BACK, ACT_RUN_FWD, ACT_RUN_BACK10,
                                            ACT_RUN_FWD10};
        static const enum action ends[] = {ACT_RUN_START, ACT_RUN_END, ACT_RUN_SLOW};
        char keys[64];
        hput(a, (*yr)++, xr, w, "The run in time", tui_ui_attr(a, UI_TITLE), 0);
        keys_of(steps, 4, keys, sizeof keys);
        help_row(a, (*yr)++, xr, keys, "back / on 0.01, 0.1 s");
        keys_of(ends, 3, keys, sizeof keys);
        help_row(a, (*yr)++, xr, keys, "t = 0, end, slow");
        (*yr)++;
    }
}

/* The key sections: the ruler's first when it is out, else the lesson's and
 * the progress keys on the left and the menu's on the right. */
static void help_sections(const struct app *a, int *yl, int *yr, int w, int xr)
{
    const int P = ACT_NEXT_LESSON, E = ACT_COUNT; /* progress: a section of its own */
    int wr = a->cols - xr - 1;
    if (a->les.ruler.on) {
        char t[48], k[16];
        tui_help_keys(ACT_MEASURE, VIEW_LESSON, "/", k, sizeof k);
        snprintf(t, sizeof t, "With the ruler (%s)", k);
        help_section(a, yl, 1, w, t, VIEW_MEASURE, 1, P);
        help_section(a, yr, xr, wr, "In a lesson", VIEW_LESSON, 1, P);
        return;
    }
    char t[48], k[16];
    tui_help_keys(ACT_YES, VIEW_CONFIRM, "/", k, sizeof k);
    snprintf(t, sizeof t, "Progress (%s confirms)", k);
    help_section(a, yl, 1, w, "In a lesson", VIEW_LESSON, 1, P);
    help_section(a, yl, 1, w, t, VIEW_LESSON, P, E);
    /* from a lesson the right column has the step's keys and the symbols instead */
    if (a->help.from != VIEW_LESSON)
        help_section(a, yr, xr, wr, "In the menu", VIEW_MENU, 1, P);
}

/* How answers may be typed, the symbols and the mouse, where there is room. */
static void help_extras(const struct app *a, int yl, int yr, int w, int xr)
{
    if (yr < HELP_ROWS - 3) {
        hput(a, yr++, xr, a->cols - xr - 1, "Answers", tui_ui_attr(a, UI_TITLE), 0);
        hput(a, yr++, xr + 2, a->cols - xr - 3,
             a->unicode ? "0.5  0,5  −0.5  30°  0.52 rad  3.49 °/s²  1005 N"
                        : "0.5  0,5  -0.5  30 deg  0.52 rad  3.49 deg/s^2  1005 N",
             A_NORMAL, 0);
        yr++;
    }
    if (a->help.from == VIEW_LESSON) {
        /* the symbols under the keys when the left column has more room */
        if (yl + 6 < HELP_ROWS && yl < yr)
            help_glossary(a, &yl, 1, w);
        else
            help_glossary(a, &yr, xr, a->cols - xr - 1);
    }
    if (a->mouse && yr < HELP_ROWS - 3) { /* no key of the table: a line of its own */
        int w2 = a->cols - xr - 3;
        hput(a, yr++, xr, a->cols - xr - 1, "Mouse", tui_ui_attr(a, UI_TITLE), 0);
        hput(a, yr++, xr + 2, w2,
             tui_text_width(tui_mouse_help) <= w2 ? tui_mouse_help : tui_mouse_help_short, A_NORMAL,
             0);
    }
}

void tui_help_draw(const struct app *a)
{
    help_bottom = 0;
    move(0, 0);
    attrset(tui_ui_attr(a, UI_HEADER));
    for (int i = 0; i < a->cols; i++)
        addch(' ');
    tui_put(0, 1, a->cols - 2, "rollab - keys", tui_ui_attr(a, UI_HEADER), 0);
    /* two columns: the lesson's keys on the left, the menu's and the step's on the right */
    int w = (a->cols - 3) / 2, yl = 2, yr = 2, xr = 2 + w + 1;
    help_sections(a, &yl, &yr, w, xr);
    if (a->help.from == VIEW_LESSON && a->set && a->les.idx >= 0)
        help_step(a, &yr, xr, w);
    help_extras(a, yl, yr, w, xr);
    tui_footer(a, tui_help_max_top(a) > 0 ? "\xe2\x86\x93\xe2\x86\x91 PgDn PgUp  more   any "
                                            "other key  back to where you were"
                                          : "any key  back to where you were");
}
