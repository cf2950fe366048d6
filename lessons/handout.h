/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* handout.h - a lesson (or all of them) as a printable document: the blocks of
 * figures/render_doc.h that `rollab lessons --print` (app/cmd_print.c) writes as
 * a PDF through the page backend, or as Markdown with the figures beside it.
 *
 * Per step: its title as a heading, its text in paragraphs, its scene built at
 * the step's values on the built-in car (a live step: the step steer's plot, run
 * to its end), the readouts at those values as tables (the lines a question
 * hides stay hidden: the numbers would give its answer away), the question with
 * its options and ruled space to answer.  An appendix gives every answer (an
 * exercise's computed by the model at the step's cases), the hint, the named
 * slips and the explanation.  The text is the lessons' own, with their citations
 * of the chapter's equations and figures; light markup becomes pango markup.
 *
 * Nothing here prints or writes files.
 */
#ifndef ROLLAB_HANDOUT_H
#define ROLLAB_HANDOUT_H

#include <stddef.h>

#include "lesson.h"
#include "render_doc.h"
#include "scene.h"
#include "status.h"

/* A figure of the handout: which step it shows (for the Markdown's file names). */
struct handout_figure {
    size_t block;     /* index of its DOC_FIGURE block */
    int lesson, step; /* the lesson's number, the step's (1-based) */
};

struct handout {
    struct render_doc doc; /* blocks point into the storage below */
    struct doc_block *blocks;
    size_t nblocks, cap;
    char **strings; /* every text the blocks point at */
    size_t nstrings, scap;
    struct scene **scenes;
    size_t nscenes, sccap;
    struct handout_figure *figures;
    size_t nfigures, fcap;
    char *title_plain;         /* doc.title */
    int failed;                /* out of memory somewhere: RB_ENOMEM */
    int headed;                /* the lesson whose heading was added last */
    const struct vehicle *car; /* the lessons' car (lesson_set.vehicle); NULL: built-in */
    struct scene *check_bar;   /* under every figure drawn at full size; NULL until one */
};

/* Build the handout of set->lessons[which] (which < 0: every lesson) on a page of
 * page_w_mm x page_h_mm.  RB_OK, RB_ENOMEM, or the status of a scene that cannot
 * be built (err says which step). */
enum rb_status handout_build(const struct lesson_set *set, int which, double page_w_mm,
                             double page_h_mm, struct handout *out, char *err, size_t err_size);
void handout_free(struct handout *h);

/* Pango markup -> Markdown for one block's text: <i> and <b> to * and **, &gt;
 * back to '>' (&lt; and &amp; stay, as HTML does), <sub> and <sup> kept as HTML,
 * Markdown's own characters escaped.  Writes at most size bytes (snprintf rules). */
size_t handout_markup_to_md(const char *markup, char *buf, size_t size);

#endif
