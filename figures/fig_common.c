#include "fig_common.h"

#include <math.h>
#include <string.h>

#define PT_MM (25.4 / 72.0)

static void grow(struct fig_bbox *b, double x, double y)
{
    if (x < b->x0)
        b->x0 = x;
    if (x > b->x1)
        b->x1 = x;
    if (y < b->y0)
        b->y0 = y;
    if (y > b->y1)
        b->y1 = y;
}

/* Estimated size of a label (mm): width of its longest line, height of its lines. */
static void text_size_est(const char *markup, double pt, double *w, double *h)
{
    char buf[512];
    scene_markup_plain(markup, true, buf, sizeof buf);
    int lines = 1, col = 0, widest = 0;
    for (const unsigned char *p = (const unsigned char *)buf; *p; p++) {
        if (*p == '\n') {
            lines++;
            col = 0;
            continue;
        }
        if ((*p & 0xC0) != 0x80) /* count code points, not bytes */
            col++;
        if (col > widest)
            widest = col;
    }
    double em = pt * PT_MM;
    *w = 0.5 * em * widest;
    *h = 1.2 * em * lines;
}

static void grow_text(struct fig_bbox *b, struct vec2 p, double dx, double dy, double gap,
                      const char *markup, double pt)
{
    double w, h;
    text_size_est(markup, pt, &w, &h);
    double sx = dx > 0.3 ? 1 : dx < -0.3 ? -1 : 0, sy = dy > 0.3 ? 1 : dy < -0.3 ? -1 : 0;
    double cx = p.x + sx * (gap + w / 2), cy = p.y + sy * (gap + h / 2);
    grow(b, cx - w / 2, cy - h / 2);
    grow(b, cx + w / 2, cy + h / 2);
}

static void anchor_dir(enum scene_anchor a, double *dx, double *dy)
{
    static const double d[9][2] = {{0, 0},  {0, 1},  {1, 1},   {1, 0}, {1, -1},
                                   {0, -1}, {-1, -1}, {-1, 0}, {-1, 1}};
    *dx = d[a][0];
    *dy = d[a][1];
}

struct fig_bbox fig_scene_bbox(const struct scene *sc)
{
    return fig_items_bbox(sc, 0);
}

struct fig_bbox fig_items_bbox(const struct scene *sc, size_t first)
{
    struct fig_bbox b = {HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    double base = sc->text_size > 0 ? sc->text_size : 10;
    for (size_t i = first; i < sc->nitems; i++) {
        const struct scene_item *it = &sc->items[i];
        const struct vec2 *p = scene_item_pts(sc, it);
        double pt = it->text_size > 0 ? it->text_size : base, dx, dy;
        switch (it->kind) {
        case SCENE_CIRCLE:
            grow(&b, p[0].x - it->r, p[0].y - it->r);
            grow(&b, p[0].x + it->r, p[0].y + it->r);
            break;
        case SCENE_ARC:
        case SCENE_ANGLE:
            for (int k = 0; k <= 16; k++) {
                double a = it->a0 + (it->a1 - it->a0) * k / 16;
                grow(&b, p[0].x + it->r * cos(a), p[0].y + it->r * sin(a));
            }
            if (it->kind == SCENE_ANGLE && it->text) {
                double am = (it->a0 + it->a1) / 2;
                struct vec2 m = {p[0].x + it->r * cos(am), p[0].y + it->r * sin(am)};
                grow_text(&b, m, cos(am), sin(am), 1.0, it->text, pt);
            }
            break;
        case SCENE_ROAD: {
            double ddx = p[1].x - p[0].x, ddy = p[1].y - p[0].y, len = hypot(ddx, ddy);
            for (size_t k = 0; k < 2; k++) {
                grow(&b, p[k].x, p[k].y);
                if (len > 0)
                    grow(&b, p[k].x + it->r * ddy / len, p[k].y - it->r * ddx / len);
            }
            break;
        }
        case SCENE_DIMENSION: {
            double ddx = p[1].x - p[0].x, ddy = p[1].y - p[0].y, len = hypot(ddx, ddy);
            if (len <= 0)
                break;
            double lx = -ddy / len, ly = ddx / len, sg = it->r >= 0 ? 1 : -1;
            double o = it->r + sg * 1.5;
            for (size_t k = 0; k < 2; k++) {
                grow(&b, p[k].x, p[k].y);
                grow(&b, p[k].x + o * lx, p[k].y + o * ly);
            }
            if (it->text) {
                struct vec2 m = {(p[0].x + p[1].x) / 2 + it->r * lx,
                                 (p[0].y + p[1].y) / 2 + it->r * ly};
                grow_text(&b, m, sg * lx, sg * ly, 0.8, it->text, pt);
            }
            break;
        }
        case SCENE_ARROW:
            grow(&b, p[0].x, p[0].y);
            grow(&b, p[1].x, p[1].y);
            if (it->text) {
                if (it->anchor == SCENE_ANCHOR_C) {
                    double ddx = p[1].x - p[0].x, ddy = p[1].y - p[0].y, len = hypot(ddx, ddy);
                    dx = len > 0 ? ddx / len : 0;
                    dy = len > 0 ? ddy / len : 0;
                } else {
                    anchor_dir(it->anchor, &dx, &dy);
                }
                grow_text(&b, p[1], dx, dy, 1.0, it->text, pt);
            }
            break;
        case SCENE_POINT:
        case SCENE_TEXT:
            grow(&b, p[0].x, p[0].y);
            if (it->text) {
                anchor_dir(it->anchor, &dx, &dy);
                grow_text(&b, p[0], dx, dy, it->kind == SCENE_POINT ? 1.6 : 0.4, it->text, pt);
            }
            break;
        default:
            for (size_t k = 0; k < it->npts; k++)
                grow(&b, p[k].x, p[k].y);
            break;
        }
    }
    return b;
}

void fig_shift(struct scene *sc, size_t first, double dx, double dy)
{
    for (size_t i = first; i < sc->nitems; i++) {
        struct scene_item *it = &sc->items[i];
        for (size_t k = 0; k < it->npts; k++) {
            sc->pts[it->first + k].x += dx;
            sc->pts[it->first + k].y += dy;
        }
    }
}

void fig_fit(struct scene *sc, double margin)
{
    struct fig_bbox b = fig_scene_bbox(sc);
    if (!(b.x1 >= b.x0))
        return;
    /* round the page to whole millimetres so pixel sizes are predictable */
    double w = ceil(b.x1 - b.x0 + 2 * margin), h = ceil(b.y1 - b.y0 + 2 * margin);
    double dx = (w - (b.x1 - b.x0)) / 2 - b.x0, dy = (h - (b.y1 - b.y0)) / 2 - b.y0;
    fig_shift(sc, 0, dx, dy);
    sc->width_mm = w;
    sc->height_mm = h;
}

void fig_place_below(struct scene *sc, size_t first, double centre_x, double *cursor, double gap)
{
    struct fig_bbox b = fig_items_bbox(sc, first);
    if (!(b.x1 >= b.x0))
        return;
    fig_shift(sc, first, centre_x - (b.x0 + b.x1) / 2, *cursor - b.y1);
    *cursor -= (b.y1 - b.y0) + gap;
}

void fig_place_right(struct scene *sc, size_t first, double *cursor, double gap)
{
    struct fig_bbox b = fig_items_bbox(sc, first);
    if (!(b.x1 >= b.x0))
        return;
    fig_shift(sc, first, *cursor - b.x0, 0);
    *cursor += (b.x1 - b.x0) + gap;
}

void fig_tag_panel(struct scene *sc, size_t first, const char *markup)
{
    struct fig_bbox b = fig_items_bbox(sc, first);
    if (b.x1 >= b.x0)
        scene_text(sc, ROLE_TEXT, (struct vec2){b.x0, b.y1 + 2}, markup, SCENE_ANCHOR_NE);
}
