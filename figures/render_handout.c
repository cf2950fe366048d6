/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* render_handout.c - a document of blocks (figures/render_doc.h) flowed down
 * PDF pages with cairo and pango: the page backend's document_to_file.
 *
 * Everything is laid out in millimetres from the page's top-left corner.  Text
 * is wrapped to the text block and broken between lines at the foot of a page;
 * a figure, a table or an answer space is never cut, it moves to the next page
 * whole.  A step's heading is kept with what follows it.  The figures are drawn
 * by render_draw_scene, the same code as the figure files, clipped to their own
 * rectangle (it paints its ground).
 */
#include "render_cairo.h"
#include "render_doc.h"

#include <cairo-pdf.h>
#include <cairo.h>
#include <errno.h>
#include <math.h>
#include <pango/pangocairo.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "outfile.h"
#include "render_draw.h"

#define MM_PT         (72.0 / 25.4)
#define MARGIN_X      20.0 /* left and right */
#define MARGIN_TOP    18.0
#define MARGIN_BOTTOM 22.0 /* the page number sits in it */
#define SIZE_BODY     10.5 /* points */
#define SIZE_NOTE     9.0
#define SIZE_TITLE    20.0
#define SIZE_HEAD     16.0
#define SIZE_SUB      12.5
#define SIZE_TABLE    8.5
#define PARA_GAP      2.4  /* mm after a paragraph */
#define RULE_STEP     8.0  /* mm between the lines of an answer space */
#define KEEP_WITH     45.0 /* mm a step heading wants below it on its page */
#define MONO_FAMILY   "CMU Typewriter Text,monospace"
#define PDF_DATE      "2018-01-01T00:00:00Z" /* as the figures' (render_files.c) */

struct flow {
    cairo_surface_t *surf;
    cairo_t *cr;
    PangoContext *pctx;
    const char *family;
    const struct render_opts *opts;
    const struct render_doc *doc;
    double x0, w, bottom; /* text block: left edge, width, lowest y, mm */
    double y;             /* where the next block starts, mm from the top */
    int page;             /* 1-based */
    bool empty;           /* nothing drawn on this page yet */
    int outline_head;     /* outline id of the last heading (0: the root) */
    bool dry;             /* counting the pages only: no figures, no outline */
    int total;            /* pages in all, from the dry run (0: unknown) */
    int *head_page;       /* the page of each DOC_HEADING in order: the dry run writes */
    size_t nheads;        /* them, the contents read them (NULL: none known) */
};

static PangoLayout *flow_layout(struct flow *f, const char *family, double size_pt,
                                PangoWeight weight, double width_mm)
{
    PangoFontDescription *fd = pango_font_description_new();
    pango_font_description_set_family(fd, family);
    pango_font_description_set_size(fd, (gint)lround(size_pt * PANGO_SCALE));
    pango_font_description_set_weight(fd, weight);
    PangoLayout *lay = pango_layout_new(f->pctx);
    pango_layout_set_font_description(lay, fd);
    pango_font_description_free(fd);
    if (width_mm > 0) {
        pango_layout_set_width(lay, (int)lround(width_mm * PANGO_SCALE));
        pango_layout_set_wrap(lay, PANGO_WRAP_WORD_CHAR);
    }
    return lay;
}

/* A Greek letter with a combining dot or two dots over it (θ̇, φ̈): the CMU fonts
 * put the mark inside a tall letter, where it cannot be seen, so the letter is
 * followed by the spacing mark, raised and pulled back over it.  em is the text
 * size in layout units.  True when p starts such a pair (4 bytes), appended to g. */
static bool greek_dotted(GString *g, const char *p, double em)
{
    const unsigned char *u = (const unsigned char *)p;
    if (!(u[0] >= 0xCD && u[0] <= 0xCF && (u[1] & 0xC0) == 0x80 && u[2] == 0xCC &&
          (u[3] == 0x87 || u[3] == 0x88)))
        return false;
    /* pango splits a span's letter spacing before and after each glyph: the dot's
     * negative spacing moves it back over the letter, and the letter keeps its place */
    g_string_append_len(g, p, 2);
    g_string_append_printf(g, "<span rise=\"%d\" letter_spacing=\"%d\">%s</span>",
                           (int)lround(0.18 * em), (int)lround(-0.6 * em),
                           u[3] == 0x87 ? "\xcb\x99" : "\xc2\xa8");
    /* a zero-width space given back the half the dot took from what follows */
    g_string_append_printf(g, "<span letter_spacing=\"%d\">\xe2\x80\x8b</span>",
                           (int)lround(0.3 * em));
    return true;
}

/* <sub> and <sup> as spans of an explicit size and rise (pango's own ignore the
 * millimetre resolution of the context); NULL when out of memory. */
static char *scripts_sized(const char *m, double size_pt)
{
    char sub[96], sup[96];
    double em = size_pt / MM_PT * PANGO_SCALE;
    snprintf(sub, sizeof sub, "<span size=\"%d\" rise=\"%d\">",
             (int)lround(0.7 * size_pt * PANGO_SCALE), (int)lround(-0.2 * em));
    snprintf(sup, sizeof sup, "<span size=\"%d\" rise=\"%d\">",
             (int)lround(0.7 * size_pt * PANGO_SCALE), (int)lround(0.38 * em));
    GString *g = g_string_sized_new(strlen(m) * 2);
    for (const char *p = m; *p;) {
        if (greek_dotted(g, p, em)) {
            p += 4;
        } else if (strncmp(p, "<sub>", 5) == 0 || strncmp(p, "<sup>", 5) == 0) {
            g_string_append(g, p[3] == 'b' ? sub : sup);
            p += 5;
        } else if (strncmp(p, "</sub>", 6) == 0 || strncmp(p, "</sup>", 6) == 0) {
            g_string_append(g, "</span>");
            p += 6;
        } else {
            g_string_append_c(g, *p++);
        }
    }
    return g_string_free(g, FALSE);
}

/* Markup when it parses (pango would warn on stderr otherwise), else plain text. */
static void set_markup_sized(PangoLayout *lay, const char *text, double size_pt)
{
    char *m = scripts_sized(text, size_pt);
    if (m && pango_parse_markup(m, -1, 0, NULL, NULL, NULL, NULL))
        pango_layout_set_markup(lay, m, -1);
    else
        pango_layout_set_text(lay, text, -1);
    g_free(m);
}

/* The same at the layout's own size. */
static void set_markup(PangoLayout *lay, const char *text)
{
    const PangoFontDescription *fd = pango_layout_get_font_description(lay);
    double size = fd ? (double)pango_font_description_get_size(fd) / PANGO_SCALE : SIZE_BODY;
    set_markup_sized(lay, text, size);
}

static double layout_height(PangoLayout *lay)
{
    PangoRectangle lr;
    pango_layout_get_extents(lay, NULL, &lr);
    return (double)lr.height / PANGO_SCALE;
}

static void draw_footer(struct flow *f)
{
    char text[512];
    const char *foot = f->doc->footer ? f->doc->footer : "";
    int n = snprintf(text, sizeof text, "%s%s%d", foot, *foot ? "  \xc2\xb7  " : "", f->page);
    if (f->total > 0 && n > 0 && (size_t)n < sizeof text)
        snprintf(text + n, sizeof text - (size_t)n, " / %d", f->total);
    PangoLayout *lay = flow_layout(f, f->family, SIZE_NOTE, PANGO_WEIGHT_NORMAL, f->w);
    pango_layout_set_text(lay, text, -1);
    pango_layout_set_alignment(lay, PANGO_ALIGN_CENTER);
    cairo_set_source_rgb(f->cr, 0.25, 0.25, 0.25);
    cairo_move_to(f->cr, f->x0, f->doc->page_h_mm - MARGIN_BOTTOM + 9.0);
    pango_cairo_show_layout(f->cr, lay);
    cairo_set_source_rgb(f->cr, 0, 0, 0);
    g_object_unref(lay);
}

static void new_page(struct flow *f)
{
    draw_footer(f);
    cairo_show_page(f->cr);
    f->page++;
    f->y = MARGIN_TOP;
    f->empty = true;
}

/* Room for h mm more on this page, or a new page (never two in a row). */
static void need(struct flow *f, double h)
{
    if (!f->empty && f->y + h > f->bottom)
        new_page(f);
}

/* A wrapped layout drawn line by line, breaking pages between lines. */
static void show_lines(struct flow *f, PangoLayout *lay, double x)
{
    PangoLayoutIter *it = pango_layout_get_iter(lay);
    double origin = f->y; /* where the layout's top would be on this page */
    do {
        PangoRectangle lr;
        pango_layout_iter_get_line_extents(it, NULL, &lr);
        double ltop = (double)lr.y / PANGO_SCALE, lh = (double)lr.height / PANGO_SCALE;
        double at = origin + ltop;
        if (!f->empty && at + lh > f->bottom) {
            new_page(f);
            origin = f->y - ltop;
            at = f->y;
        }
        double base = (double)pango_layout_iter_get_baseline(it) / PANGO_SCALE;
        cairo_move_to(f->cr, x, origin + base);
        pango_cairo_show_layout_line(f->cr, pango_layout_iter_get_line_readonly(it));
        f->empty = false;
        f->y = at + lh;
    } while (pango_layout_iter_next_line(it));
    pango_layout_iter_free(it);
}

static void block_text(struct flow *f, const struct doc_block *b, double size, PangoWeight wt,
                       double gap)
{
    PangoLayout *lay = flow_layout(f, f->family, size, wt, f->w);
    set_markup(lay, b->text ? b->text : "");
    show_lines(f, lay, f->x0);
    g_object_unref(lay);
    f->y += gap;
}

/* An outline entry pointing at the current position. */
static int outline_add(struct flow *f, int parent, const char *markup)
{
    char *plain = NULL, attrs[96];
    if (!pango_parse_markup(markup, -1, 0, NULL, &plain, NULL, NULL))
        plain = g_strdup(markup);
    snprintf(attrs, sizeof attrs, "page=%d pos=[%.1f %.1f]", f->page, f->x0 * MM_PT, f->y * MM_PT);
    int id = cairo_pdf_surface_add_outline(f->surf, parent, plain, attrs, 0);
    g_free(plain);
    return id;
}

static void block_heading(struct flow *f, const struct doc_block *b, bool sub)
{
    /* a lesson starts a page, unless only the document's title is above it */
    if (!sub && !f->empty && f->y > f->doc->page_h_mm / 3)
        new_page(f);
    else if (!sub && !f->empty)
        f->y += 6.0;
    if (sub) {
        need(f, KEEP_WITH);
        if (!f->empty)
            f->y += 3.0;
    }
    int id = f->dry ? 0
                    : outline_add(f, sub ? f->outline_head : CAIRO_PDF_OUTLINE_ROOT,
                                  b->text ? b->text : "");
    if (!sub)
        f->outline_head = id;
    if (!sub && f->dry && f->head_page)
        f->head_page[f->nheads++] = f->page;
    block_text(f, b, sub ? SIZE_SUB : SIZE_HEAD, PANGO_WEIGHT_BOLD, sub ? 1.8 : 4.0);
    if (!sub) { /* a rule under the lesson's title */
        cairo_set_line_width(f->cr, 0.3);
        cairo_move_to(f->cr, f->x0, f->y - 2.5);
        cairo_line_to(f->cr, f->x0 + f->w, f->y - 2.5);
        cairo_stroke(f->cr);
        f->y += 1.0;
    }
}

static void block_title(struct flow *f, const struct doc_block *b)
{
    PangoLayout *lay = flow_layout(f, f->family, SIZE_TITLE, PANGO_WEIGHT_BOLD, f->w);
    pango_layout_set_alignment(lay, PANGO_ALIGN_CENTER);
    set_markup(lay, b->text ? b->text : "");
    f->y += 10.0;
    show_lines(f, lay, f->x0);
    g_object_unref(lay);
    f->y += 8.0;
}

/* The scale a figure is drawn at: its wanted width, at most the text block's,
 * and at most 45 % of the text block's height; a figure to measure at full size
 * when it fits. */
static double figure_scale(const struct flow *f, const struct doc_block *b)
{
    const struct scene *sc = b->scene;
    if (b->true_scale && sc->width_mm <= f->doc->page_w_mm - 30.0 &&
        sc->height_mm <= f->bottom - MARGIN_TOP - 12.0)
        return 1.0;
    double want = b->width_mm > 0 ? b->width_mm : sc->width_mm;
    double s = fmin(want, f->w) / sc->width_mm;
    double maxh = (f->bottom - MARGIN_TOP) * 0.45;
    return sc->height_mm * s > maxh ? maxh / sc->height_mm : s;
}

/* A scene at its own size, or smaller to fit the text block and the page. */
static void block_figure(struct flow *f, const struct doc_block *b)
{
    const struct scene *sc = b->scene;
    if (!sc || !(sc->width_mm > 0) || !(sc->height_mm > 0))
        return;
    double s = figure_scale(f, b);
    double w = sc->width_mm * s, h = sc->height_mm * s;
    PangoLayout *cap = NULL;
    double caph = 0;
    if (b->text && *b->text) {
        cap = flow_layout(f, f->family, SIZE_NOTE, PANGO_WEIGHT_NORMAL, f->w);
        pango_layout_set_alignment(cap, PANGO_ALIGN_CENTER);
        set_markup(cap, b->text);
        caph = layout_height(cap) + 1.5;
    }
    const struct scene *bar = s == 1.0 ? b->check_bar : NULL;
    double barh = bar ? bar->height_mm + 2.5 : 0;
    need(f, h + barh + caph + 2.0);
    double x = f->x0 + (f->w - w) / 2;
    cairo_save(f->cr);
    cairo_rectangle(f->cr, x, f->y + 1.0, w, h);
    cairo_clip(f->cr);
    cairo_translate(f->cr, x, f->y + 1.0);
    if (!f->dry)
        render_draw_scene(f->cr, sc, s, f->family, f->opts);
    cairo_restore(f->cr);
    f->y += h + 2.0;
    if (bar) { /* 1:1 as the figure, centred under it; its ground painted in its box only */
        double bx = f->x0 + (f->w - bar->width_mm) / 2;
        cairo_save(f->cr);
        cairo_rectangle(f->cr, bx, f->y, bar->width_mm, bar->height_mm);
        cairo_clip(f->cr);
        cairo_translate(f->cr, bx, f->y);
        if (!f->dry)
            render_draw_scene(f->cr, bar, 1.0, f->family, f->opts);
        cairo_restore(f->cr);
        f->y += barh;
    }
    f->empty = false;
    if (cap) {
        show_lines(f, cap, f->x0);
        g_object_unref(cap);
    }
    f->y += PARA_GAP;
}

/* The widest row at size_pt, mm. */
static double rows_width(struct flow *f, const struct doc_block *b, double size_pt, double *lh)
{
    PangoLayout *lay = flow_layout(f, MONO_FAMILY, size_pt, PANGO_WEIGHT_NORMAL, 0);
    double wmax = 0;
    *lh = 0;
    for (size_t i = 0; i < b->nrows; i++) {
        pango_layout_set_text(lay, b->rows[i], -1);
        PangoRectangle lr;
        pango_layout_get_extents(lay, NULL, &lr);
        wmax = fmax(wmax, (double)lr.width / PANGO_SCALE);
        *lh = fmax(*lh, (double)lr.height / PANGO_SCALE);
    }
    g_object_unref(lay);
    return wmax;
}

/* Monospaced rows in a thin frame, a caption above; smaller type when too wide. */
static void block_table(struct flow *f, const struct doc_block *b)
{
    const double pad = 2.0;
    double size = SIZE_TABLE, lh;
    double wmax = rows_width(f, b, size, &lh);
    if (wmax > f->w - 2 * pad) {
        size *= (f->w - 2 * pad) / wmax;
        wmax = rows_width(f, b, size, &lh);
    }
    PangoLayout *cap = flow_layout(f, f->family, SIZE_NOTE, PANGO_WEIGHT_BOLD, f->w);
    set_markup(cap, b->text ? b->text : "");
    double caph = b->text ? layout_height(cap) + 0.8 : 0;
    double h = (double)b->nrows * lh + 2 * pad;
    need(f, caph + h + PARA_GAP);
    if (b->text) {
        cairo_move_to(f->cr, f->x0, f->y);
        pango_cairo_show_layout(f->cr, cap);
        f->y += caph;
    }
    g_object_unref(cap);
    cairo_set_line_width(f->cr, 0.2);
    cairo_rectangle(f->cr, f->x0, f->y, wmax + 2 * pad, h);
    cairo_stroke(f->cr);
    PangoLayout *lay = flow_layout(f, MONO_FAMILY, size, PANGO_WEIGHT_NORMAL, 0);
    for (size_t i = 0; i < b->nrows; i++) {
        pango_layout_set_text(lay, b->rows[i], -1);
        cairo_move_to(f->cr, f->x0 + pad, f->y + pad + (double)i * lh);
        pango_cairo_show_layout(f->cr, lay);
    }
    g_object_unref(lay);
    f->y += h + PARA_GAP;
    f->empty = false;
}

/* A label, then ruled lines in a light frame: room to write an answer by hand. */
static void block_answer(struct flow *f, const struct doc_block *b)
{
    double h = b->height_mm > RULE_STEP ? b->height_mm : RULE_STEP;
    need(f, h + PARA_GAP);
    cairo_set_source_rgb(f->cr, 0.55, 0.55, 0.55);
    cairo_set_line_width(f->cr, 0.2);
    cairo_rectangle(f->cr, f->x0, f->y, f->w, h);
    cairo_stroke(f->cr);
    cairo_set_source_rgb(f->cr, 0.75, 0.75, 0.75);
    for (double y = f->y + RULE_STEP; y < f->y + h - 1.0; y += RULE_STEP) {
        cairo_move_to(f->cr, f->x0 + 2.0, y);
        cairo_line_to(f->cr, f->x0 + f->w - 2.0, y);
        cairo_stroke(f->cr);
    }
    cairo_set_source_rgb(f->cr, 0, 0, 0);
    if (b->text) {
        PangoLayout *lay = flow_layout(f, f->family, SIZE_NOTE, PANGO_WEIGHT_NORMAL, 0);
        set_markup(lay, b->text);
        cairo_move_to(f->cr, f->x0 + 2.0, f->y + RULE_STEP - 1.0 - layout_height(lay));
        pango_cairo_show_layout(f->cr, lay);
        g_object_unref(lay);
    }
    f->y += h + PARA_GAP + 1.0;
    f->empty = false;
}

static double text_height(struct flow *f, const char *text, double size, PangoWeight wt,
                          double width)
{
    PangoLayout *lay = flow_layout(f, f->family, size, wt, width);
    set_markup(lay, text ? text : "");
    double h = layout_height(lay);
    g_object_unref(lay);
    return h;
}

/* About how much a block takes on the page, mm (for keeping blocks together). */
static double block_height(struct flow *f, const struct doc_block *b)
{
    double lh;
    switch (b->kind) {
    case DOC_PARA: return text_height(f, b->text, SIZE_BODY, PANGO_WEIGHT_NORMAL, f->w) + PARA_GAP;
    case DOC_NOTE: return text_height(f, b->text, SIZE_NOTE, PANGO_WEIGHT_NORMAL, f->w) + 2.0;
    case DOC_SUBHEADING: return text_height(f, b->text, SIZE_SUB, PANGO_WEIGHT_BOLD, f->w) + 5.0;
    case DOC_ANSWER: return fmax(b->height_mm, RULE_STEP) + PARA_GAP + 1.0;
    case DOC_TABLE:
        rows_width(f, b, SIZE_TABLE, &lh);
        return (double)b->nrows * lh + 4.0 + PARA_GAP +
               (b->text ? text_height(f, b->text, SIZE_NOTE, PANGO_WEIGHT_BOLD, f->w) + 0.8 : 0);
    case DOC_FIGURE:
        if (!b->scene || !(b->scene->width_mm > 0))
            return 0;
        return b->scene->height_mm * figure_scale(f, b) + 4.0 + PARA_GAP +
               (b->text ? text_height(f, b->text, SIZE_NOTE, PANGO_WEIGHT_NORMAL, f->w) + 1.5 : 0);
    default: return 0;
    }
}

/* Blocks i.. that keep with the next one: all on a new page when they do not fit
 * on this one (and do fit on a page). */
static void keep_together(struct flow *f, const struct render_doc *doc, size_t i)
{
    if (!doc->blocks[i].keep_next)
        return;
    double h = 0;
    size_t k = i;
    for (; k < doc->nblocks && (k == i || doc->blocks[k - 1].keep_next); k++)
        h += block_height(f, &doc->blocks[k]);
    if (h < f->bottom - MARGIN_TOP)
        need(f, h);
}

/* One line of the contents: the heading left, its page right. */
static void contents_line(struct flow *f, const char *text, int page)
{
    PangoLayout *l = flow_layout(f, f->family, SIZE_BODY, PANGO_WEIGHT_NORMAL, f->w - 25.0);
    set_markup(l, text);
    PangoLayout *r = flow_layout(f, f->family, SIZE_BODY, PANGO_WEIGHT_NORMAL, 20.0);
    char num[16];
    snprintf(num, sizeof num, "%d", page);
    pango_layout_set_text(r, page > 0 ? num : "", -1);
    pango_layout_set_alignment(r, PANGO_ALIGN_RIGHT);
    double h = layout_height(l);
    need(f, h);
    cairo_move_to(f->cr, f->x0 + 5.0, f->y);
    pango_cairo_show_layout(f->cr, l);
    cairo_move_to(f->cr, f->x0 + f->w - 20.0, f->y);
    pango_cairo_show_layout(f->cr, r);
    f->y += h + 1.2;
    f->empty = false;
    g_object_unref(l);
    g_object_unref(r);
}

/* The headings of the whole document and their pages (known after the dry run). */
static void block_contents(struct flow *f, const struct doc_block *b)
{
    if (b->text)
        block_text(f, b, SIZE_SUB, PANGO_WEIGHT_BOLD, 1.8);
    size_t k = 0;
    for (size_t i = 0; i < f->doc->nblocks; i++) {
        const struct doc_block *h = &f->doc->blocks[i];
        if (h->kind != DOC_HEADING)
            continue;
        int page = !f->dry && f->head_page && k < f->nheads ? f->head_page[k] : 0;
        contents_line(f, h->text ? h->text : "", page);
        k++;
    }
    f->y += PARA_GAP * 2;
}

static void flow_block(struct flow *f, const struct doc_block *b)
{
    switch (b->kind) {
    case DOC_TITLE: block_title(f, b); break;
    case DOC_HEADING: block_heading(f, b, false); break;
    case DOC_SUBHEADING: block_heading(f, b, true); break;
    case DOC_PARA: block_text(f, b, SIZE_BODY, PANGO_WEIGHT_NORMAL, PARA_GAP); break;
    case DOC_NOTE: block_text(f, b, SIZE_NOTE, PANGO_WEIGHT_NORMAL, PARA_GAP * 0.7); break;
    case DOC_FIGURE: block_figure(f, b); break;
    case DOC_TABLE: block_table(f, b); break;
    case DOC_ANSWER: block_answer(f, b); break;
    case DOC_CONTENTS: block_contents(f, b); break;
    case DOC_PAGE_BREAK:
        if (!f->empty)
            new_page(f);
        break;
    default: break;
    }
}

/* Fixed font options and a millimetre resolution, as the figures have them. */
static PangoContext *flow_context(cairo_t *cr)
{
    PangoContext *pctx = pango_cairo_create_context(cr);
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    pango_cairo_context_set_font_options(pctx, fo);
    cairo_font_options_destroy(fo);
    pango_cairo_context_set_resolution(pctx, 25.4);
    pango_context_set_round_glyph_positions(pctx, FALSE);
    pango_cairo_update_context(cr, pctx);
    return pctx;
}

static void set_doc_metadata(cairo_surface_t *s, const struct render_doc *doc,
                             const struct render_opts *opts)
{
    const char *date = opts && opts->date ? opts->date : PDF_DATE;
    char creator[64];
    snprintf(creator, sizeof creator, "rollab %s", ROLLAB_VERSION);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, date);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, date);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, creator);
    if (doc->title)
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, doc->title);
    if (doc->subject)
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_SUBJECT, doc->subject);
    if (opts && opts->reproduce)
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_KEYWORDS, opts->reproduce);
}

static cairo_status_t file_write(void *closure, const unsigned char *data, unsigned int length)
{
    return fwrite(data, 1, length, closure) == length ? CAIRO_STATUS_SUCCESS
                                                      : CAIRO_STATUS_WRITE_ERROR;
}

/* Lay every block out on the surface's pages; the last page gets its footer.
 * total > 0: the page count for the footers; dry: count only (returned in *pages). */
static cairo_status_t flow_all(cairo_surface_t *s, const struct render_doc *doc,
                               const struct render_opts *opts, bool dry, int *pages, int *head_page,
                               size_t *nheads)
{
    struct flow f = {.surf = s,
                     .opts = opts,
                     .doc = doc,
                     .x0 = MARGIN_X,
                     .w = doc->page_w_mm - 2 * MARGIN_X,
                     .bottom = doc->page_h_mm - MARGIN_BOTTOM,
                     .y = MARGIN_TOP,
                     .page = 1,
                     .empty = true,
                     .dry = dry,
                     .total = dry ? 0 : *pages,
                     .head_page = head_page,
                     .nheads = dry ? 0 : *nheads};
    f.family = render_font_resolve(opts && opts->font_family ? opts->font_family : NULL);
    f.cr = cairo_create(s);
    cairo_scale(f.cr, MM_PT, MM_PT);
    f.pctx = flow_context(f.cr);
    for (size_t i = 0; i < doc->nblocks; i++) {
        keep_together(&f, doc, i);
        flow_block(&f, &doc->blocks[i]);
    }
    draw_footer(&f);
    cairo_show_page(f.cr);
    *pages = f.page;
    if (dry)
        *nheads = f.nheads;
    g_object_unref(f.pctx);
    cairo_status_t st = cairo_status(f.cr);
    cairo_destroy(f.cr);
    return st;
}

/* The pages the document takes, from a run of the same layout on a recording
 * surface (text is laid out the same; the figures are not drawn). */
static cairo_status_t count_pages(const struct render_doc *doc, const struct render_opts *opts,
                                  int *pages, int *head_page, size_t *nheads)
{
    cairo_surface_t *rec = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
    cairo_status_t st = cairo_surface_status(rec);
    if (st == CAIRO_STATUS_SUCCESS)
        st = flow_all(rec, doc, opts, true, pages, head_page, nheads);
    cairo_surface_destroy(rec);
    return st;
}

enum rb_status render_document_to_file(const struct render_doc *doc, const char *path,
                                       const struct render_opts *opts)
{
    if (!doc || !path || !(doc->page_w_mm > 2 * MARGIN_X + 20) ||
        !(doc->page_h_mm > MARGIN_TOP + MARGIN_BOTTOM + 40))
        return RB_EINVAL;
    for (size_t i = 0; i < doc->nblocks; i++)
        if (doc->blocks[i].scene && !scene_ok(doc->blocks[i].scene))
            return RB_ENOMEM;
    struct outfile of;
    if (outfile_open(&of, path))
        return RB_EIO;
    cairo_surface_t *s = cairo_pdf_surface_create_for_stream(
        file_write, of.fp, doc->page_w_mm * MM_PT, doc->page_h_mm * MM_PT);
    set_doc_metadata(s, doc, opts);
    cairo_status_t st = cairo_surface_status(s);
    int pages = 0;
    size_t nheads = 0;
    int *head_page = calloc(doc->nblocks + 1, sizeof *head_page);
    if (!head_page)
        st = CAIRO_STATUS_NO_MEMORY;
    if (st == CAIRO_STATUS_SUCCESS)
        st = count_pages(doc, opts, &pages, head_page, &nheads);
    if (st == CAIRO_STATUS_SUCCESS)
        st = flow_all(s, doc, opts, false, &pages, head_page, &nheads);
    free(head_page);
    cairo_surface_finish(s);
    if (st == CAIRO_STATUS_SUCCESS)
        st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) {
        int e = st == CAIRO_STATUS_WRITE_ERROR ? (errno ? errno : EIO) : ENOMEM;
        outfile_abort(&of);
        errno = e;
        return e == ENOMEM ? RB_ENOMEM : RB_EIO;
    }
    return outfile_commit(&of) ? RB_EIO : RB_OK;
}
