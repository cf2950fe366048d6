/* fig_plots.h - the plot scenes of figures/fig_plots.c that other commands draw
 * from their own data: `rollab simulate --plot FILE` turns its run into the
 * time-history plot of "plot-step" and writes it with render_scene_to_file()
 * (figures/render_cairo.h).
 */
#ifndef ROLLAB_FIG_PLOTS_H
#define ROLLAB_FIG_PLOTS_H

#include "dynamics.h"
#include "scene.h"
#include "status.h"

/* Four stacked plots against time of a run: roll angle (deg), lateral
 * acceleration of M (m/s^2), and the load transfers dZ1, dZ2 (kN, eq. 9.46), each
 * with roll inertia (the run) and without it (the run's quasi-static columns).
 * title (markup, may be NULL) goes above the legend.  out must be scene_init'ed;
 * the page size is set here.  RB_EINVAL for fewer than two samples. */
enum rb_status fig_plot_run(const struct dyn_run *run, const char *title, struct scene *out);

#endif
