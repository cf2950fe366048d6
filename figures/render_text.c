/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* render_text.c - labels (render_page.h): pango markup laid out in millimetres,
 * placed beside their point, a white halo stroked round them where something lies
 * beneath. */
#include "render_page.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* <sub> and <sup> as explicit spans: pango's own font_scale for them ignores the
 * context's resolution and would come out at screen size in a millimetre space. */
static char *expand_scripts(const char *markup, double size_pt)
{
    char sub[96], sup[96];
    double em = size_pt * PT_MM * PANGO_SCALE; /* the em in Pango units of user space */
    snprintf(sub, sizeof sub, "<span size=\"%d\" rise=\"%d\">",
             (int)lround(0.7 * size_pt * PANGO_SCALE), (int)lround(-0.2 * em));
    snprintf(sup, sizeof sup, "<span size=\"%d\" rise=\"%d\">",
             (int)lround(0.7 * size_pt * PANGO_SCALE), (int)lround(0.38 * em));
    size_t cap = strlen(markup) * 8 + 1, len = 0;
    char *out = malloc(cap);
    if (!out)
        return NULL;
    for (const char *p = markup; *p;) {
        const char *rep = NULL;
        size_t skip = 0;
        if (strncmp(p, "<sub>", 5) == 0)
            rep = sub, skip = 5;
        else if (strncmp(p, "<sup>", 5) == 0)
            rep = sup, skip = 5;
        else if (strncmp(p, "</sub>", 6) == 0 || strncmp(p, "</sup>", 6) == 0)
            rep = "</span>", skip = 6;
        size_t n = rep ? strlen(rep) : 1;
        if (len + n + 1 > cap) {
            cap = (len + n + 1) * 2;
            char *q = realloc(out, cap);
            if (!q) {
                free(out);
                return NULL;
            }
            out = q;
        }
        if (rep) {
            memcpy(out + len, rep, n);
            p += skip;
        } else {
            out[len] = *p++;
        }
        len += n;
    }
    out[len] = '\0';
    return out;
}

static PangoLayout *make_layout(const struct page *pg, const char *markup, double size_pt)
{
    /* sizes in points: the context's resolution makes a point PT_MM user units (mm) */
    pango_font_description_set_size(pg->font, (gint)lround(size_pt * PANGO_SCALE));
    pango_context_set_font_description(pg->pctx, pg->font);
    PangoLayout *lay = pango_layout_new(pg->pctx);
    pango_layout_set_font_description(lay, pg->font);
    pango_layout_set_alignment(lay, PANGO_ALIGN_CENTER);
    /* invalid markup would make pango warn on stderr: check it first, show it plain */
    char *expanded = expand_scripts(markup, size_pt);
    const char *m = expanded ? expanded : markup;
    if (pango_parse_markup(m, -1, 0, NULL, NULL, NULL, NULL))
        pango_layout_set_markup(lay, m, -1);
    else
        pango_layout_set_text(lay, markup, -1);
    free(expanded);
    return lay;
}

static double text_size(const struct page *pg, const struct scene_item *it)
{
    if (it->text_size > 0)
        return it->text_size;
    return pg->sc->text_size > 0 ? pg->sc->text_size : 10;
}

/* Logical size of a text in mm. */
static void text_extent(PangoLayout *lay, double *w, double *h)
{
    PangoRectangle lr;
    pango_layout_get_extents(lay, NULL, &lr);
    *w = (double)lr.width / PANGO_SCALE;
    *h = (double)lr.height / PANGO_SCALE;
}

/* Unit direction from a point to where its text goes, for an anchor. */
static void anchor_dir(enum scene_anchor a, double *dx, double *dy)
{
    static const double d[9][2] = {{0, 0},  {0, 1},   {1, 1},  {1, 0}, {1, -1},
                                   {0, -1}, {-1, -1}, {-1, 0}, {-1, 1}};
    *dx = d[a][0];
    *dy = d[a][1];
}

/* True when cr draws into an image whose pixels under the stroke of the current
 * path are all white already: a label's white halo there changes nothing, and
 * stroking glyph outlines is the costliest thing in a figure.  Vector surfaces
 * keep every halo (their bytes must not depend on what lies beneath). */
static bool halo_over_white(cairo_t *cr)
{
    cairo_surface_t *t = cairo_get_target(cr);
    if (cairo_surface_get_type(t) != CAIRO_SURFACE_TYPE_IMAGE ||
        cairo_image_surface_get_format(t) != CAIRO_FORMAT_RGB24)
        return false;
    /* the stroke stays within half its width of the path (round joins; the glyph
     * outlines are closed, so no caps): the path's box grown by that is enough, and
     * far cheaper to have than the stroke's own extents */
    double ux0, uy0, ux1, uy1, r = cairo_get_line_width(cr) / 2;
    cairo_path_extents(cr, &ux0, &uy0, &ux1, &uy1);
    ux0 -= r;
    uy0 -= r;
    ux1 += r;
    uy1 += r;
    double xs[4] = {ux0, ux1, ux0, ux1}, ys[4] = {uy0, uy0, uy1, uy1};
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (int i = 0; i < 4; i++) {
        cairo_user_to_device(cr, &xs[i], &ys[i]);
        x0 = fmin(x0, xs[i]);
        x1 = fmax(x1, xs[i]);
        y0 = fmin(y0, ys[i]);
        y1 = fmax(y1, ys[i]);
    }
    int w = cairo_image_surface_get_width(t), h = cairo_image_surface_get_height(t);
    /* one pixel more on each side for antialiasing */
    int ix0 = (int)fmax(0, floor(x0) - 1), iy0 = (int)fmax(0, floor(y0) - 1);
    int ix1 = (int)fmin(w - 1, ceil(x1) + 1), iy1 = (int)fmin(h - 1, ceil(y1) + 1);
    if (!(x1 >= x0) || ix1 < ix0 || iy1 < iy0)
        return true; /* nothing of it on the image */
    cairo_surface_flush(t);
    const unsigned char *px = cairo_image_surface_get_data(t);
    int stride = cairo_image_surface_get_stride(t);
    for (int y = iy0; y <= iy1; y++) {
        const uint32_t *row = (const uint32_t *)(const void *)(px + (size_t)y * (size_t)stride);
        for (int x = ix0; x <= ix1; x++)
            if ((row[x] & 0xffffffu) != 0xffffffu)
                return false;
    }
    return true;
}

/* Draw text so that its box sits beside p in direction (dx, dy) (page, y up) at
 * distance gap; (0, 0) centres it on p.  A white halo keeps crossing lines off. */
static void draw_text_dir(const struct page *pg, struct vec2 p, double dx, double dy, double gap,
                          const char *markup, double size_pt, enum scene_role role, bool halo)
{
    if (!markup || !markup[0] || !render_in_box(pg, p))
        return;
    PangoLayout *lay = make_layout(pg, markup, size_pt);
    double w, h;
    text_extent(lay, &w, &h);
    /* box centre: beyond the point by gap plus the half-extent along the direction;
     * diagonal anchors use the box corner (the "NE" text's lower-left corner) */
    double sx = dx > 0.3 ? 1 : dx < -0.3 ? -1 : 0, sy = dy > 0.3 ? 1 : dy < -0.3 ? -1 : 0;
    double cx = p.x, cy = p.y;
    if (sx || sy) {
        double n = hypot(sx, sy);
        cx += sx * (gap / n + w / 2);
        cy += sy * (gap / n + h / 2 * 0.8); /* logical boxes carry some leading */
    }
    double x0 = X(cx) - w / 2, y0 = Y(pg, cy) - h / 2;
    cairo_t *cr = pg->cr;
    cairo_move_to(cr, x0, y0);
    pango_cairo_layout_path(cr, lay);
    render_set_bg(pg);
    cairo_set_line_width(cr, HALO);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_dash(cr, NULL, 0, 0);
    if (!halo || halo_over_white(cr))
        cairo_new_path(cr); /* white on white: the same pixels without the stroke */
    else
        cairo_stroke(cr);
    cairo_move_to(cr, x0, y0);
    render_set_colour(
        cr, render_cairo_stroke_colour(&pg->look, role == ROLE_REFERENCE ? ROLE_REFERENCE : role));
    pango_cairo_show_layout(cr, lay);
    g_object_unref(lay);
}

static void draw_text(const struct page *pg, struct vec2 p, enum scene_anchor a, double gap,
                      const char *markup, double size_pt, enum scene_role role, bool halo)
{
    double dx, dy;
    anchor_dir(a, &dx, &dy);
    draw_text_dir(pg, p, dx, dy, gap, markup, size_pt, role, halo);
}

/* Text role colours: plot labels keep their series colour; everything else black. */
static enum scene_role text_role(enum scene_role r)
{
    return (r >= ROLE_PLOT_1 && r <= ROLE_PLOT_4) || r == ROLE_REFERENCE ? r : ROLE_TEXT;
}

/* The text of an item, drawn after every line of the scene so that its white halo
 * clears the lines it crosses (a draughtsman breaks a line under a label). */
void render_text_item(const struct page *pg, const struct scene_item *it)
{
    const struct vec2 *p = scene_item_pts(pg->sc, it);
    if (!it->text || !it->text[0] || it->npts < 1)
        return;
    double size = text_size(pg, it);
    switch (it->kind) {
    case SCENE_DIMENSION: {
        if (it->npts < 2)
            return;
        double dx = p[1].x - p[0].x, dy = p[1].y - p[0].y, len = hypot(dx, dy);
        if (len <= 0)
            return;
        double lx = -dy / len, ly = dx / len, off = it->r, sg = off >= 0 ? 1 : -1;
        struct vec2 m = {(p[0].x + p[1].x) / 2 + off * lx, (p[0].y + p[1].y) / 2 + off * ly};
        if (len < 2.5 * ARROW_LEN) {
            /* arrows outside (draw_dimension): the text goes beside the tail beyond
             * the second end, not squeezed between two lines a hair apart */
            double along = len / 2 + (ARROW_LEN + 2.0) / 2 + 0.5;
            m.x += along * dx / len;
            m.y += along * dy / len;
        }
        draw_text_dir(pg, m, sg * lx, sg * ly, 0.8, it->text, size, ROLE_TEXT, true);
        break;
    }
    case SCENE_ANGLE: {
        double am = (it->a0 + it->a1) / 2;
        struct vec2 m = {p[0].x + it->r * cos(am), p[0].y + it->r * sin(am)};
        draw_text_dir(pg, m, cos(am), sin(am), LABEL_GAP, it->text, size, text_role(it->role),
                      true);
        break;
    }
    case SCENE_ARROW: {
        if (it->npts < 2)
            return;
        double dx = p[1].x - p[0].x, dy = p[1].y - p[0].y, len = hypot(dx, dy);
        if (len <= 0)
            return;
        if (it->anchor == SCENE_ANCHOR_C) /* centred on the head is never wanted */
            draw_text_dir(pg, p[1], dx / len, dy / len, LABEL_GAP, it->text, size,
                          text_role(it->role), true);
        else
            draw_text(pg, p[1], it->anchor, LABEL_GAP, it->text, size, text_role(it->role), true);
        break;
    }
    case SCENE_POINT:
        draw_text(pg, p[0], it->anchor, LABEL_GAP + DOT_R, it->text, size, text_role(it->role),
                  true);
        break;
    case SCENE_TEXT:
        draw_text(pg, p[0], it->anchor, 0.4, it->text, size, text_role(it->role), !it->no_halo);
        break;
    default: break;
    }
}
