/* tui_measure.c - the ruler and protractor over a drawing with a known scale
 * (lessons/measure.h): one panel of the drawing at a time, a cursor moved by
 * cells, up to three marks; the readout gives the cursor and the marks in the
 * panel's metres, the distances between marks and the angle at the middle one. */
#include "tui.h"

#include <stdio.h>
#include <string.h>

#include "curses_compat.h"

static const struct lesson_step *step_of(const struct app *a)
{
    return &a->set->lessons[a->lesson].steps[a->step];
}

void tui_measure_reset(struct app *a, int panel)
{
    a->measuring = false;
    a->nmarks = 0;
    a->panel = panel;
    a->cur_col = -1; /* centred when the ruler comes out */
    a->cur_row = -1;
}

void tui_measure_prepare(struct app *a)
{
    const struct lesson_step *st = step_of(a);
    a->frames_ok = measure_frames_of(st->scene, a->values, &a->frames) == RB_OK &&
                   a->frames.n > 0;
    if (!a->frames_ok)
        return;
    if (a->panel < 0 || a->panel >= (int)a->frames.n)
        a->panel = 0;
    const struct measure_frame *f = &a->frames.f[a->panel];
    measure_keep_band(&a->scene, f->bottom, f->top);
}

/* A page point in dots of the canvas (the same fit as the cells). */
static struct vec2 page_dots(const struct measure_fit *f, struct vec2 mm)
{
    return (struct vec2){f->ox + mm.x * f->scale, f->oy + (f->page_h - mm.y) * f->scale};
}

void tui_measure_finish(struct app *a)
{
    struct canvas *c = &a->canvas;
    struct readout_text *ro = &a->readouts[a->nreadouts - 1];
    memset(ro, 0, sizeof *ro);
    if (!a->frames_ok || c->cols < 1 || c->rows < 1) {
        snprintf(ro->lines[0], sizeof ro->lines[0], "The ruler has no scale on this drawing.");
        ro->nlines = 1;
        ro->width = (int)strlen(ro->lines[0]);
        return;
    }
    a->fit = (struct measure_fit){c->cols, c->rows, c->scale, c->ox, c->oy, c->page_h};
    if (a->cur_col < 0 || a->cur_row < 0) {
        a->cur_col = c->cols / 2;
        a->cur_row = c->rows / 2;
    }
    if (a->cur_col >= c->cols)
        a->cur_col = c->cols - 1;
    if (a->cur_row >= c->rows)
        a->cur_row = c->rows - 1;
    /* the ruler's lines between the marks, and to the cursor while measuring */
    for (int i = 0; i + 1 < a->nmarks; i++) {
        struct vec2 p = page_dots(&a->fit, a->marks[i]), q = page_dots(&a->fit, a->marks[i + 1]);
        canvas_line(c, p.x, p.y, q.x, q.y, ROLE_HIGHLIGHT);
    }
    const struct measure_frame *f = &a->frames.f[a->panel];
    struct vec2 cur = measure_cell_to_page(&a->fit, a->cur_col, a->cur_row);
    measure_format(&a->fit, f, a->panel, cur, a->marks, a->nmarks, a->unicode, ro);
    if (!a->measuring && ro->nlines >= 2)
        snprintf(ro->lines[1], sizeof ro->lines[1], "press m to put the ruler on the drawing");
    while (ro->nlines < 5) /* a steady height: the drawing does not jump as marks come */
        ro->lines[ro->nlines++][0] = '\0';
}

void tui_measure_handle(struct app *a, enum action act)
{
    const struct lesson_step *st = step_of(a);
    if (!st->measure) {
        snprintf(a->status, sizeof a->status, "This step has nothing to measure.");
        a->dirty = true;
        return;
    }
    int dc = 0, dr = 0;
    a->status[0] = '\0';
    switch (act) {
    case ACT_MEASURE:
        a->measuring = !a->measuring;
        break;
    case ACT_BACK: a->measuring = false; break;
    case ACT_CUR_LEFT: dc = -1; break;
    case ACT_CUR_RIGHT: dc = 1; break;
    case ACT_CUR_UP: dr = -1; break;
    case ACT_CUR_DOWN: dr = 1; break;
    case ACT_CUR_LEFT5: dc = -5; break;
    case ACT_CUR_RIGHT5: dc = 5; break;
    case ACT_CUR_UP5: dr = -5; break;
    case ACT_CUR_DOWN5: dr = 5; break;
    case ACT_MARK:
        if (!a->frames_ok)
            break;
        if (a->nmarks >= MEASURE_MAX_MARKS)
            a->nmarks = 0;
        a->marks[a->nmarks++] = measure_cell_to_page(&a->fit, a->cur_col, a->cur_row);
        break;
    case ACT_UNMARK:
        if (a->nmarks > 0)
            a->nmarks--;
        break;
    case ACT_CLEAR_MARKS: a->nmarks = 0; break;
    case ACT_CASE_NEXT:
    case ACT_CASE_PREV:
        if (a->frames_ok && a->frames.n > 1) {
            int n = (int)a->frames.n;
            tui_measure_reset(a, (a->panel + (act == ACT_CASE_NEXT ? 1 : n - 1)) % n);
            a->measuring = true;
        }
        break;
    default: return;
    }
    if (dc || dr) {
        int c = a->cur_col + dc, r = a->cur_row + dr;
        if (c < 0)
            c = 0;
        if (r < 0)
            r = 0;
        if (c >= a->canvas.cols)
            c = a->canvas.cols - 1;
        if (r >= a->canvas.rows)
            r = a->canvas.rows - 1;
        a->cur_col = c;
        a->cur_row = r;
    }
    tui_lesson_refresh(a);
}

bool tui_measure_click(struct app *a, int col, int row)
{
    const struct lesson_step *st = step_of(a);
    if (!st->measure || !a->frames_ok || a->scene_error[0] || col < 0 || row < 0 ||
        col >= a->canvas.cols || row >= a->canvas.rows)
        return false;
    a->status[0] = '\0';
    a->measuring = true; /* a click on the drawing brings the ruler out */
    a->cur_col = col;
    a->cur_row = row;
    tui_measure_handle(a, ACT_MARK);
    return true;
}

void tui_measure_draw(const struct app *a)
{
    const struct lesson_step *st = step_of(a);
    if (!st->measure || !a->frames_ok || a->scene_error[0])
        return;
    const struct rect *r = &a->layout.scene;
    const struct canvas *c = &a->canvas;
    char g[16];
    for (int i = 0; i < a->nmarks; i++) {
        int col, row;
        if (!measure_page_to_cell(&a->fit, a->marks[i], &col, &row))
            continue;
        char d[2] = {(char)('1' + i), '\0'};
        tui_put(r->y + 1 + row, r->x + col, 1, d, tui_ui_attr(a, UI_FOCUS), 0);
    }
    if (a->measuring && a->cur_col >= 0 && a->cur_col < c->cols && a->cur_row < c->rows) {
        canvas_glyph(c, a->cur_col, a->cur_row, g);
        if (g[0] == ' ' && !g[1])
            strcpy(g, "+");
        tui_put(r->y + 1 + a->cur_row, r->x + a->cur_col, 1, g, A_REVERSE | A_BOLD, 0);
    }
}
