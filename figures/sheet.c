/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* sheet.c - the two A4 pages of an exercise sheet (figures/sheet.h). */
#include "sheet.h"
#include "units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MARGIN_X 15.0  /* mm, left and right */
#define HEAD_Y   285.0 /* mm, the header's baseline region */
#define HEAD_H   14.0  /* mm taken by the header (title line and scale line) */
#define FOOT_H   31.0  /* mm kept at the foot of page 1: the check bar and its words */
#define BAR_Y    22.0  /* mm, the check bar's height on page 1 */
#define TICK     2.0   /* mm, the bar's small ticks; the ends and the middle are longer */
#define TEXT_PT  10.0
#define SMALL_PT 8.5

static struct vec2 v2(double x, double y)
{
    return (struct vec2){x, y};
}

/* Copy every item of src into dst moved by off (page mm); the panels' tags keep
 * pointing at their titles. */
static void paste(struct scene *dst, const struct scene *src, struct vec2 off)
{
    size_t base = dst->nitems;
    for (size_t i = 0; i < src->nitems && scene_ok(dst); i++) {
        const struct scene_item *s = &src->items[i];
        const struct vec2 *p = scene_item_pts(src, s);
        struct vec2 q[64], *moved = s->npts <= 64 ? q : malloc(s->npts * sizeof *moved);
        if (!moved) {
            dst->failed = true;
            return;
        }
        for (size_t k = 0; k < s->npts; k++)
            moved[k] = v2(p[k].x + off.x, p[k].y + off.y);
        struct scene_item *it = scene_polyline(dst, s->style, s->role, moved, s->npts);
        if (moved != q)
            free(moved);
        if (!it)
            return;
        size_t first = it->first;
        char *text = s->text ? strdup(s->text) : NULL;
        *it = *s;
        it->first = first;
        it->text = text;
        if (s->text && !text)
            dst->failed = true;
        if (s->panel)
            it->panel = s->panel + base;
    }
}

static void text_at(struct scene *sc, double x, double y, const char *markup, enum scene_anchor a,
                    double pt)
{
    struct scene_item *it = scene_text(sc, ROLE_TEXT, v2(x, y), markup, a);
    if (it) {
        it->text_size = pt;
        it->no_halo = true; /* the sheet's own words stand clear of every line */
    }
}

/* The sheet's id and the page number on every page, a rule under them. */
static void header(struct scene *sc, const struct exercise_set *set, int page)
{
    char buf[160];
    snprintf(buf, sizeof buf, "<b>rollab \xc2\xb7 exercise 9.9.1 \xc2\xb7 sheet %lu</b>",
             (unsigned long)set->seed);
    text_at(sc, MARGIN_X, HEAD_Y + 4, buf, SCENE_ANCHOR_SE, 12);
    snprintf(buf, sizeof buf, "sheet %lu \xc2\xb7 page %d of %d", (unsigned long)set->seed, page,
             SHEET_PAGES);
    text_at(sc, SHEET_WIDTH_MM - MARGIN_X, HEAD_Y + 4, buf, SCENE_ANCHOR_SW, TEXT_PT);
    scene_line(sc, SCENE_THIN, ROLE_DEFAULT, v2(MARGIN_X, HEAD_Y - 2.5),
               v2(SHEET_WIDTH_MM - MARGIN_X, HEAD_Y - 2.5));
}

void sheet_check_bar(struct scene *sc, double x0, double y)
{
    scene_line(sc, SCENE_THICK, ROLE_DIMENSION, v2(x0, y), v2(x0 + SHEET_BAR_MM, y));
    for (int k = 0; k <= 10; k++) {
        double x = x0 + 10.0 * k, h = (k % 5 == 0) ? 2 * TICK : TICK;
        scene_line(sc, SCENE_THIN, ROLE_DIMENSION, v2(x, y - h), v2(x, y + TICK));
    }
    text_at(sc, x0, y - 2 * TICK - 0.5, "0", SCENE_ANCHOR_S, SMALL_PT);
    text_at(sc, x0 + 50, y - 2 * TICK - 0.5, "50", SCENE_ANCHOR_S, SMALL_PT);
    text_at(sc, x0 + SHEET_BAR_MM, y - 2 * TICK - 0.5, "100 mm", SCENE_ANCHOR_S, SMALL_PT);
    text_at(sc, x0 + SHEET_BAR_MM / 2, y + TICK + 1.5,
            "Check bar: 100 mm long when printed at 100 %. If it is not, print again at "
            "\xe2\x80\x9c"
            "actual size\xe2\x80\x9d.",
            SCENE_ANCHOR_N, SMALL_PT);
}

/* Page 1: the drawing at its scale, the scale said in words, the check bar. */
static enum rb_status page_drawing(struct scene *pg, const struct exercise_set *set, double phi,
                                   struct sheet_layout *lay)
{
    struct scene d;
    scene_init(&d, 0, 0);
    enum rb_status st = exercise_scene_build(set, phi, false, &d);
    if (!st)
        st = exercise_scene_panels(set, phi, lay->panel);
    double top = HEAD_Y - HEAD_H + 6, room = top - FOOT_H;
    if (!st && (d.width_mm > SHEET_WIDTH_MM - 2 * 5 || d.height_mm > room))
        st = RB_ERANGE;
    if (st) {
        scene_free(&d);
        return st;
    }
    struct vec2 off = v2((SHEET_WIDTH_MM - d.width_mm) / 2, top - d.height_mm);
    paste(pg, &d, off);
    scene_free(&d);
    /* 1000/mm_per_m is the office scale (1:15) to a rounding error */
    lay->scale_n = round(1e6 * (1000 / lay->panel[0].mm_per_m)) / 1e6;
    for (int i = 0; i < EXERCISE_CASES; i++) {
        struct exercise_scene_panel *g = &lay->panel[i];
        g->top += off.y;
        g->bottom += off.y;
        g->origin = v2(g->origin.x + off.x, g->origin.y + off.y);
        g->break_x0 += g->break_side ? off.x : 0;
        g->break_x1 += g->break_side ? off.x : 0;
    }
    char buf[256];
    snprintf(buf, sizeof buf,
             "<b>Scale 1:%g \xe2\x80\x94 print at 100 %%</b> (no "
             "\xe2\x80\x9c"
             "fit to page\xe2\x80\x9d): 1 mm on the paper is %g mm on the car.  "
             "<i>\xcf\x86</i> = %g\xc2\xb0.",
             lay->scale_n, lay->scale_n, phi / DEG);
    text_at(pg, MARGIN_X, HEAD_Y - 4, buf, SCENE_ANCHOR_SE, TEXT_PT);
    lay->bar_x0 = (SHEET_WIDTH_MM - SHEET_BAR_MM) / 2;
    lay->bar_y = BAR_Y;
    sheet_check_bar(pg, lay->bar_x0, lay->bar_y);
    return scene_ok(pg) ? RB_OK : RB_ENOMEM;
}

/* The task in rollab's words, one line an item (the scene has no line breaking). */
static double task_text(struct scene *pg, double phi, double y)
{
    char l0[200];
    snprintf(l0, sizeof l0,
             "Page 1 shows three axles in front view, seen from ahead of the "
             "car, rolled by <i>\xcf\x86</i> = %+g\xc2\xb0 (left side up):",
             phi / DEG);
    const char *lines[] = {
        "<b>Exercise 9.9.1: camber change under roll</b>",
        l0,
        "the reference pose thin and dashed, the rolled pose thick.  The car's left wheel is on "
        "the page's right.",
        "For each case, 1 (top) to 3 (bottom):",
        "  1.  Measure with a ruler the height <i>b</i> of <i>C</i>, the instantaneous centre "
        "of the left wheel's carrier,",
        "       and the height <i>q</i> of the no-roll centre <i>Q</i>, both above the road; "
        "turn them into metres with the scale.",
        "  2.  Work out the ratio (<i>q</i> \xe2\x88\x92 <i>b</i>)/<i>b</i> and the camber "
        "change of eq. (9.52), \xce\x94<i>\xce\xb3</i> = \xe2\x88\x92((<i>q</i> \xe2\x88\x92 "
        "<i>b</i>)/<i>b</i>) <i>\xcf\x86</i>.",
        "  3.  Check \xce\x94<i>\xce\xb3</i> with a protractor: the angle between a rolled wheel's "
        "plane (dash-dot) and the road normal.",
        "Signs: \xce\x94<i>\xce\xb3</i> is the turn of both wheels about the forward axis, "
        "positive the same way as <i>\xcf\x86</i>: it is",
        "the camber of the <i>right</i> wheel (on the page's left), top outward positive.  The "
        "left wheel's camber is \xe2\x88\x92\xce\x94<i>\xce\xb3</i>.",
        "In a broken view only the lateral distances across the break are not at scale; "
        "heights and angles are.",
    };
    for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++) {
        text_at(pg, MARGIN_X, y, lines[i], SCENE_ANCHOR_SE, i ? TEXT_PT : 12);
        y -= i == 0 || i == 2 || i == 7 ? 8.5 : 5.6;
    }
    return y;
}

static void box(struct scene *sc, double x, double y, double w, double h)
{
    struct vec2 r[4] = {v2(x, y), v2(x + w, y), v2(x + w, y - h), v2(x, y - h)};
    scene_polygon(sc, SCENE_THIN, ROLE_DEFAULT, r, 4, false);
}

static const char *layout_words(enum susp_layout l)
{
    return vehicle_layout_title(l);
}

/* Empty boxes, a row a case: q, b, the ratio, the camber. */
static double answer_boxes(struct scene *pg, const struct exercise_set *set, double y)
{
    static const char *const head[] = {"<i>q</i> (m)", "<i>b</i> (m)",
                                       "(<i>q</i> \xe2\x88\x92 <i>b</i>)/<i>b</i>",
                                       "\xce\x94<i>\xce\xb3</i> (\xc2\xb0)"};
    const double x0 = MARGIN_X + 52, w = 29, gap = 2.5, h = 11;
    text_at(pg, MARGIN_X, y, "<b>Answers</b>", SCENE_ANCHOR_SE, 11);
    y -= 9;
    for (int c = 0; c < 4; c++)
        text_at(pg, x0 + c * (w + gap) + w / 2, y, head[c], SCENE_ANCHOR_S, TEXT_PT);
    y -= 6;
    for (int i = 0; i < EXERCISE_CASES; i++) {
        char buf[96];
        snprintf(buf, sizeof buf, "<b>Case %d</b>  %s", i + 1, layout_words(set->axle[i].layout));
        text_at(pg, MARGIN_X, y - h / 2 + 2.2, buf, SCENE_ANCHOR_SE, TEXT_PT);
        for (int c = 0; c < 4; c++)
            box(pg, x0 + c * (w + gap), y, w, h);
        y -= h + 3;
    }
    return y;
}

/* Page 2: the task, name and answer boxes, tolerances and the checker's command. */
static enum rb_status page_task(struct scene *pg, const struct exercise_set *set, double phi)
{
    double y = task_text(pg, phi, HEAD_Y - 8);
    y -= 6;
    text_at(pg, MARGIN_X, y, "Name", SCENE_ANCHOR_SE, TEXT_PT);
    box(pg, MARGIN_X + 20, y + 1.5, 100, 9);
    y -= 16;
    y = answer_boxes(pg, set, y);
    char buf[256];
    y -= 4;
    snprintf(buf, sizeof buf,
             "Tolerances: ratio \xc2\xb1%.2f, \xce\x94<i>\xce\xb3</i> "
             "\xc2\xb1%.1f\xc2\xb0.  Give \xce\x94<i>\xce\xb3</i> in degrees.",
             EXERCISE_TOL_RATIO, EXERCISE_TOL_CAMBER_DEG);
    text_at(pg, MARGIN_X, y, buf, SCENE_ANCHOR_SE, TEXT_PT);
    y -= 7;
    text_at(pg, MARGIN_X, y,
            "To have your answers checked, one ratio and one camber per case "
            "in the order 1, 2, 3:",
            SCENE_ANCHOR_SE, TEXT_PT);
    y -= 6.5;
    snprintf(buf, sizeof buf, "rollab check 9.9.1 --seed %lu --ratio R1,R2,R3 --camber C1,C2,C3",
             (unsigned long)set->seed);
    text_at(pg, MARGIN_X + 6, y, buf, SCENE_ANCHOR_SE, TEXT_PT);
    return scene_ok(pg) ? RB_OK : RB_ENOMEM;
}

enum rb_status sheet_build(const struct exercise_set *set, double phi,
                           struct scene pages[SHEET_PAGES], struct sheet_layout *layout)
{
    struct sheet_layout lay;
    for (int p = 0; p < SHEET_PAGES; p++)
        scene_init(&pages[p], SHEET_WIDTH_MM, SHEET_HEIGHT_MM);
    if (!set || !isfinite(phi))
        return RB_EINVAL;
    for (int p = 0; p < SHEET_PAGES; p++)
        header(&pages[p], set, p + 1);
    enum rb_status st = page_drawing(&pages[0], set, phi, &lay);
    if (!st)
        st = page_task(&pages[1], set, phi);
    if (!st && layout)
        *layout = lay;
    return st;
}
