/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* sheet.h - a student's exercise sheet for exercise 9.9.1: two A4 pages as scenes
 * (figures/scene.h), for `rollab check 9.9.1 --sheet`.
 *
 * Page 1 is the drawing of the three cases (figures/exercise_scene.h) pasted at its
 * own office scale 1:n, unchanged, so that a ruler and a protractor on the printed
 * page give q, b and the camber; a 100 mm check bar at its foot says whether the
 * page was printed at 100 %.  Page 2 is the task, the sign convention, answer boxes
 * and how to have the answers checked.  Every page carries the seed as the sheet's
 * id in its header.
 *
 * Units: page millimetres, y up, A4 portrait (210 x 297 mm): the PDF backend makes
 * 595.28 x 841.89 pt pages, 1 mm of scene is 1 mm of paper.
 */
#ifndef ROLLAB_SHEET_H
#define ROLLAB_SHEET_H

#include "exercise.h"
#include "exercise_scene.h"
#include "scene.h"
#include "status.h"

#define SHEET_PAGES     2
#define SHEET_WIDTH_MM  210.0
#define SHEET_HEIGHT_MM 297.0
#define SHEET_BAR_MM    100.0 /* the check bar's length on paper */

/* Where things are on page 1 (page mm), for the tests and the answer key. */
struct sheet_layout {
    double scale_n;                                    /* the drawing's scale, 1:scale_n */
    struct exercise_scene_panel panel[EXERCISE_CASES]; /* each case, moved onto the sheet */
    double bar_x0, bar_y; /* the check bar runs from (bar_x0, bar_y) to bar_x0 + 100 mm */
};

/* A 100 mm bar from (x0, y) to the right with a tick every 10 mm, its numbers below
 * and a line above that says what it is for: the reader's proof of a print at
 * 100 %.  It takes SHEET_BAR_BELOW mm below y and SHEET_BAR_ABOVE above. */
#define SHEET_BAR_BELOW 8.0
#define SHEET_BAR_ABOVE 8.0
void sheet_check_bar(struct scene *sc, double x0, double y);

/* The two pages of the sheet of set at roll phi (rad): pages[] are scene_init'ed
 * here and the caller scene_free()s both, whatever the status.  layout may be NULL.
 * RB_ERANGE when the drawing does not fit the page at any scale the drawing offers;
 * statuses of exercise_scene_build() otherwise. */
enum rb_status sheet_build(const struct exercise_set *set, double phi,
                           struct scene pages[SHEET_PAGES], struct sheet_layout *layout);

#endif
