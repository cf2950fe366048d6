/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* render_doc.h - a printable document as a list of blocks, for the page backend
 * (render_cairo.h's document_to_file, laid out by figures/render_handout.c): the
 * lesson handouts of `rollab lessons --print` (lessons/handout.c).
 *
 * The backend flows the blocks down pages of page_w_mm x page_h_mm: paragraphs
 * wrapped by pango at the text width, figures drawn by the same code as the
 * figure files (a scene is never cut by a page break: it goes to the next page
 * whole, scaled down to fit the text block when it is wider or taller), tables
 * of monospaced lines in a frame, ruled space to write an answer in, and the page
 * number at the foot of every page.  Headings become the PDF's outline.
 *
 * Text is pango markup as the scenes' labels are (<i>, <b>, <sub>, <sup>, the
 * entities &lt; &gt; &amp;), in CMU Serif with the fallback of render_cairo.h;
 * tables are in CMU Typewriter Text.  The document owns nothing: the builder
 * keeps the strings and scenes alive until the file is written.
 */
#ifndef ROLLAB_RENDER_DOC_H
#define ROLLAB_RENDER_DOC_H

#include <stddef.h>

#include "scene.h"

enum doc_block_kind {
    DOC_TITLE = 0,  /* the document's title, large, centred */
    DOC_HEADING,    /* a lesson: starts a new page, in the outline */
    DOC_SUBHEADING, /* a step, in the outline under its heading */
    DOC_PARA,       /* a wrapped paragraph */
    DOC_NOTE,       /* a paragraph in a smaller size (captions, the appendix's notes) */
    DOC_FIGURE,     /* a scene, centred; `text` an optional caption below it */
    DOC_TABLE,      /* rows[] monospaced lines in a frame; `text` its caption above */
    DOC_ANSWER,     /* ruled space of height_mm to write an answer in */
    DOC_PAGE_BREAK,
    DOC_CONTENTS, /* the document's headings with their page numbers; `text` a title */
    DOC_BLOCK_KIND_COUNT
};

struct doc_block {
    enum doc_block_kind kind;
    const char *text;          /* markup (may be NULL for FIGURE, TABLE, ANSWER) */
    const struct scene *scene; /* DOC_FIGURE */
    double width_mm;           /* DOC_FIGURE: wanted width on paper (0: the scene's own) */
    const char *const *rows;   /* DOC_TABLE: plain UTF-8 lines, no markup */
    size_t nrows;
    double height_mm;              /* DOC_ANSWER */
    int true_scale;                /* DOC_FIGURE: at full size (1:1, to be measured with a
                                      ruler) whenever it fits inside 15 mm margins */
    const struct scene *check_bar; /* DOC_FIGURE at full size: drawn 1:1 under it, centred
                                      (a 100 mm bar that proves the print's scale) */
    int keep_next;                 /* on the same page as the next block (a question and its
                                      answer space, a figure and its tables), when they fit */
};

struct render_doc {
    const char *title;   /* PDF Title */
    const char *subject; /* PDF Subject */
    const char *footer;  /* beside the page number on every page, plain text */
    double page_w_mm, page_h_mm;
    const struct doc_block *blocks;
    size_t nblocks;
};

/* Page sizes, mm: ISO A4 and US Letter (8.5 x 11 in). */
#define DOC_A4_W     210.0
#define DOC_A4_H     297.0
#define DOC_LETTER_W 215.9
#define DOC_LETTER_H 279.4

#endif
