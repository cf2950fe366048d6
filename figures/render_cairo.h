/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* render_cairo.h - the page backend: a scene (figures/scene.h) drawn with cairo
 * and pango into PNG (written with libpng, figures/png_meta.h), SVG, PDF, EPS
 * (cairo's PostScript surface in EPS mode) or GIF (giflib, figures/render_gif.h);
 * several frames of one size make a PDF of one frame a page or an animated GIF.
 *
 * Units: the scene is in millimetres, y up; PNG pixels are mm * dpi / 25.4, SVG
 * PDF and EPS are in points (72 per inch) whatever the dpi; GIF pixels as PNG's.  Line weights
 * follow the textbook convention (docs/style.md): thick 0.5 mm, thin 0.25 mm, hidden dashed, centre
 * dash-dot, hatching 0.18 mm at 45 degrees every 2.2 mm.
 *
 * Text: pango markup in CMU Serif (fonts-cmu); when that family is not installed
 * the generic "serif" is used.  Font options are fixed (grey antialiasing, no
 * hinting, no hinted metrics) so the same scene gives the same bytes on one
 * machine, and the layout does not change with the resolution.
 *
 * Files are written atomically (figures/outfile.h).  PDF and EPS carry a fixed
 * creation date (or the one given in render_opts), so reruns are byte-identical;
 * SVG carries the labels as invisible text (searchable) beside cairo's glyph
 * outlines.  The look (print, slides, dark; mono) is render_opts's.
 */
#ifndef ROLLAB_RENDER_CAIRO_H
#define ROLLAB_RENDER_CAIRO_H

#include <stdbool.h>
#include <stddef.h>

#include "outfile.h"
#include "registry.h"
#include "scene.h"
#include "status.h"

enum render_format {
    RENDER_PNG = 0,
    RENDER_SVG,
    RENDER_PDF,
    RENDER_EPS, /* cairo's PostScript surface in EPS mode */
    RENDER_GIF, /* giflib; several frames make an animation */
    RENDER_FORMAT_COUNT
};

/* What a file says about itself: PNG text chunks, PDF/SVG title. */
struct fig_meta {
    const char *title;       /* PNG Title, PDF Title */
    const char *description; /* PNG Description: a caption */
    const char *source;      /* PNG Source: "redrawn after Guiggiani, ..." (may be NULL) */
};

#define RENDER_DPI_MIN       50
#define RENDER_DPI_MAX       1200
#define RENDER_FONT_DEFAULT  "CMU Serif"
#define RENDER_FONT_FALLBACK "serif"

/* "png", "svg", "pdf", "eps", "gif" (case-insensitive) -> format; -1 otherwise. */
int render_format_from_name(const char *name);
/* The format a file name's extension names; -1 when it has none of those. */
int render_format_from_path(const char *path);
/* "png", "svg", "pdf", "eps", "gif". */
const char *render_format_name(enum render_format f);

/* The meta data of a registered figure.  source_buf (at least 160 bytes) holds the
 * Source text that out->source points to. */
void render_meta_for(const struct fig_def *def, struct fig_meta *out, char *source_buf,
                     size_t source_size);

/* The family text is set in: `wanted` when fontconfig knows it, else the fallback
 * "serif".  NULL asks for RENDER_FONT_DEFAULT. */
const char *render_font_resolve(const char *wanted);

#define RENDER_FONT_SANS "CMU Sans Serif"

/* Colours and weights: print (black on white, the textbook look), slides (the
 * same, lines half as thick again, for a projector), dark (light lines on a dark
 * ground). */
enum render_theme {
    RENDER_THEME_PRINT = 0,
    RENDER_THEME_SLIDES,
    RENDER_THEME_DARK,
    RENDER_THEME_COUNT
};

/* "print", "slides", "dark" -> theme; -1 otherwise. */
int render_theme_from_name(const char *name);

struct render_opts {
    const char *font_family; /* NULL: RENDER_FONT_DEFAULT (with the fallback) */
    enum render_theme theme;
    bool mono; /* black only (greys kept for fills); curves differ by dash
                  and marker (figures/plot.h), not colour */
    /* How to make the file again (the command line, rollab's version, the vehicle
     * file's SHA-256): PNG iTXt "Comment", PDF Keywords, SVG <metadata>, EPS
     * %%rollab comment.  NULL: none. */
    const char *reproduce;
    /* The PDF dates (ISO 8601, "2026-12-17T10:00:00Z"); NULL: a fixed date, so that
     * reruns give the same bytes. */
    const char *date;
    /* sc points to nframes scenes of one size (0 counts as 1): PDF makes a page of
     * each, GIF an animation of frame_delay_cs hundredths of a second a frame;
     * the other formats take one frame only (RB_EINVAL). */
    size_t nframes;
    int frame_delay_cs;
};

/* Draw sc into path as format; dpi (RENDER_DPI_MIN..MAX) sets PNG pixels.
 * RB_EINVAL for a bad dpi or an empty page, RB_EIO when the file cannot be
 * written (errno says why; the target is left as it was), RB_ENOMEM. */
enum rb_status render_scene_to_file(const struct scene *sc, const struct fig_meta *meta,
                                    const char *path, enum render_format format, double dpi);
/* The same with options. */
enum rb_status render_scene_to_file_opts(const struct scene *sc, const struct fig_meta *meta,
                                         const char *path, enum render_format format, double dpi,
                                         const struct render_opts *opts);

/* Page size in PNG pixels at dpi (what render_scene_to_file makes). */
void render_png_size(const struct scene *sc, double dpi, int *width, int *height);

/* --- pixels for a terminal (the lesson player's image mode, app/graphics.h) --------- */

enum render_palette {
    RENDER_PALETTE_LIGHT = 0, /* the page: dark ink on white */
    RENDER_PALETTE_DARK,      /* for a dark terminal: lightness inverted, hues kept */
};

enum render_pixel_format {
    RENDER_PIX_RGB24 = 0, /* cairo's: one native-endian 32-bit 0x??RRGGBB per pixel */
    RENDER_PIX_RGBA8,     /* bytes R, G, B, 255 */
};

struct render_pixel_opts {
    enum render_palette palette;
    enum render_pixel_format format;
    /* The part of the page to fit, page mm (x0 < x1, y0 < y1, y up); all zero: the
     * whole page.  Fitted into the buffer keeping its aspect, centred. */
    double view_x0, view_y0, view_x1, view_y1;
    const char *font_family; /* NULL: RENDER_FONT_DEFAULT (with the fallback) */
};

/* Draw sc into the caller's buffer of width x height pixels, stride bytes a row
 * (at least 4 * width, a multiple of 4).  RB_EINVAL for a bad size or view or an
 * empty page, RB_ENOMEM.  opts may be NULL (light, RGB24, the whole page). */
enum rb_status render_scene_to_pixels(const struct scene *sc, const struct render_pixel_opts *opts,
                                      unsigned char *buf, int width, int height, int stride);
/* Pixels per page mm and the buffer position of the page's top-left corner for a
 * view fitted into width x height (what render_scene_to_pixels draws with). */
void render_pixels_fit(const struct scene *sc, const struct render_pixel_opts *opts, int width,
                       int height, double *scale, double *ox, double *oy);

/* A terminal's image protocols (figures/render_image.c: sixel and iTerm2 encoded
 * with libchafa, kitty as PNG). */
enum render_image_proto {
    RENDER_IMAGE_SIXEL = 0, /* DEC sixels (xterm -ti vt340, foot, mlterm, WezTerm, ...) */
    RENDER_IMAGE_KITTY,     /* the kitty graphics protocol, a PNG (f=100) that asks no
                               reply (q=2) and leaves the cursor (C=1) */
    RENDER_IMAGE_ITERM2,    /* iTerm2's inline file (OSC 1337) */
    RENDER_IMAGE_PROTO_COUNT
};

struct render_image_opts {
    enum render_image_proto proto;
    int cols, rows;     /* the cells the image covers */
    int cell_w, cell_h; /* pixels of one cell */
    unsigned kitty_id;  /* kitty: the image id (1 when 0); a new image of an id
                           replaces the old one and its placements */
};

/* The escape sequence that shows width x height RGBA8 pixels (stride bytes a row)
 * over o->cols x o->rows cells from the cursor; the caller frees *out.
 * RB_EINVAL for bad sizes, RB_ENOMEM. */
enum rb_status render_encode_image(const unsigned char *rgba, int width, int height, int stride,
                                   const struct render_image_opts *o, char **out, size_t *len);

/* The renderer module (rollab-cairo.so) exports exactly one symbol,
 * `render_backend_cairo`, of this type.  The program looks it up on first use
 * (app/render_loader.c) and calls through it; the tests link the same functions
 * directly.  RENDER_BACKEND_ABI changes whenever this struct does, so a module
 * from another build is refused instead of called wrongly. */
/* 7: the check bar of a document's figure; 6: text without a halo; 5: documents; 3: pixels; 2: the
 * options of the teacher's kit */
#define RENDER_BACKEND_ABI 7

struct render_doc; /* figures/render_doc.h */

struct render_backend {
    int abi; /* RENDER_BACKEND_ABI */
    const char *(*font_resolve)(const char *wanted);
    enum rb_status (*scene_to_file)(const struct scene *sc, const struct fig_meta *meta,
                                    const char *path, enum render_format format, double dpi,
                                    const struct render_opts *opts);
    enum rb_status (*scene_to_pixels)(const struct scene *sc, const struct render_pixel_opts *opts,
                                      unsigned char *buf, int width, int height, int stride);
    enum rb_status (*encode_image)(const unsigned char *rgba, int width, int height, int stride,
                                   const struct render_image_opts *o, char **out, size_t *len);
    enum rb_status (*document_to_file)(const struct render_doc *doc, const char *path,
                                       const struct render_opts *opts);
};

extern const struct render_backend render_backend_cairo;

/* Load the renderer module and read the font configuration in a thread of its own
 * while the caller goes on (builds its scenes); render_preload_wait() waits for it.
 * Processes forked after the wait (app/batch.h) find both done instead of each doing
 * them again, and no thread is left at the fork.  Linked directly (the tests) there
 * is no module to load: both do nothing. */
void render_preload_start(void);
void render_preload_wait(void);

/* A batch of files (app/batch.c's workers) committed at its end, all at once:
 * figures/outfile.h's outfile_defer_begin, outfile_defer_tag and outfile_defer_end
 * for the files the program writes and those the renderer module writes alike. */
void render_defer_begin(void);
void render_defer_tag(long tag);
int render_defer_end(outfile_lost_fn lost, void *ctx);

/* Why the drawing functions returned RB_EMODULE (the module could not be loaded,
 * or is from another build); NULL when nothing failed.  Linked directly (the
 * tests), the backend is always there and this is NULL. */
const char *render_backend_error(void);

/* A document of blocks (figures/render_doc.h: the lesson handouts) as a PDF of
 * doc's page size, written atomically; opts gives the font family, the date and
 * the reproduce line (Keywords), as for a figure.  RB_EINVAL for a page too small
 * for the margins, RB_EIO (errno) when the file cannot be written, RB_ENOMEM. */
enum rb_status render_document_to_file(const struct render_doc *doc, const char *path,
                                       const struct render_opts *opts);

#endif
