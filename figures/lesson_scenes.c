/* lesson_scenes.c - scenes that only the lessons show (not batch figures).
 * figures/registry.c appends these to its table. */
#include "registry.h"

const struct fig_def *const lesson_scene_defs[] = {NULL};
const size_t lesson_scene_count = 0;
