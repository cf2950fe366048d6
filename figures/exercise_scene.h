/* exercise_scene.h - the drawing of exercise 9.9.1 (Fig. 9.10): three axles in
 * front view, one panel each, top to bottom, for measuring with a ruler and a
 * protractor.
 *
 * Page: millimetres, x to the right, y up (figures/scene.h).  The front view is
 * seen from ahead of the car, so the body's +y (left) is the page's +x and a
 * positive roll phi turns the body counter-clockwise on the page.  Each panel has
 * its own scale (printed in the panel) so that the left wheel's instantaneous centre
 * C, the no-roll centre Q, and the axle all fit: ratios and angles do not depend on
 * the scale.
 *
 * Drawn per panel: the reference pose thin (links, wheels), the construction of C
 * and Q for the left wheel (arm lines extended, the line P-C-Q), the heights q and b
 * dimensioned, and the pose rolled by phi about M_i thick, with each wheel's plane
 * (dash-dot) and a road normal at each contact for the protractor.
 */
#ifndef ROLLAB_EXERCISE_SCENE_H
#define ROLLAB_EXERCISE_SCENE_H

#include <stdbool.h>

#include "exercise.h"
#include "registry.h"
#include "scene.h"
#include "status.h"

/* Build the drawing of set at roll phi (rad) into out (scene_init'ed by the caller;
 * the page size is set here).  with_values writes q and b's values beside their
 * symbols.  Statuses of exercise_solve()/axle_pose(); RB_ENOMEM when the scene ran
 * out of memory. */
enum rb_status exercise_scene_build(const struct exercise_set *set, double phi,
                                    bool with_values, struct scene *out);

/* "9.10": the book's three cases (params: phi deg, values no|yes). */
extern const struct fig_def fig_def_9_10;
/* "exercise-practice" (lesson-only): the cases of one seed (params: seed, phi deg,
 * values no|yes). */
extern const struct fig_def fig_def_exercise_practice;

#endif
