/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* bench_matplotlib.c - rollab's batch figures at 300 dpi against matplotlib doing
 * the same work, side by side in one run: the display list of every batch figure
 * is dumped as text and tests/matplotlib_figures.py draws it with matplotlib
 * (Debian's python3-matplotlib) at the same page size and resolution; then the two
 * whole commands are run once each untimed, then timed in turn, RUNS times each,
 * and the medians and their ratio printed (target of the project: rollab at least 30x faster).
 * Nothing fails on a target: a benchmark only reports. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness.h"
#include "registry.h"
#include "render_cairo.h"
#include "timing.h"

enum { RUNS = 3 };

/* ROLLAB_BENCH_KEEP=1 keeps the figures of both (their folder is printed). */

#define PYTHON "/usr/bin/python3"

static void put_text(FILE *f, const char *t)
{
    for (; t && *t; t++)
        fputc(*t == '\n' ? ' ' : *t, f);
    fputc('\n', f);
}

static void dump_item(FILE *f, const struct scene *sc, const struct scene_item *it)
{
    const struct vec2 *p = scene_item_pts(sc, it);
    double size = it->text_size > 0 ? it->text_size : sc->text_size > 0 ? sc->text_size : 10;
    switch (it->kind) {
    case SCENE_POLYLINE:
    case SCENE_POLYGON:
        fprintf(f, "%c %d %d %d %zu", it->kind == SCENE_POLYLINE ? 'L' : 'P', it->style, it->role,
                it->filled, it->npts);
        for (size_t i = 0; i < it->npts; i++)
            fprintf(f, " %.4f %.4f", p[i].x, p[i].y);
        fputc('\n', f);
        break;
    case SCENE_CIRCLE:
        fprintf(f, "C %d %d %d %.4f %.4f %.4f\n", it->style, it->role, it->filled, p[0].x, p[0].y,
                it->r);
        break;
    case SCENE_ARC:
    case SCENE_ANGLE:
        fprintf(f, "A %d %d %.4f %.4f %.4f %.5f %.5f\n", it->style, it->role, p[0].x, p[0].y, it->r,
                it->a0, it->a1);
        if (it->kind == SCENE_ANGLE && it->text) {
            fprintf(f, "T %.4f %.4f 0 %.1f ", p[0].x + it->r, p[0].y, size);
            put_text(f, it->text);
        }
        break;
    case SCENE_ROAD:
        fprintf(f, "R %.4f %.4f %.4f %.4f %.4f\n", p[0].x, p[0].y, p[1].x, p[1].y,
                it->r > 0 ? it->r : 2.5);
        break;
    case SCENE_DIMENSION:
    case SCENE_ARROW:
        if (it->npts < 2)
            break;
        fprintf(f, "%c %.4f %.4f %.4f %.4f %.4f ", it->kind == SCENE_DIMENSION ? 'D' : 'V', p[0].x,
                p[0].y, p[1].x, p[1].y, it->r);
        put_text(f, it->text);
        break;
    case SCENE_POINT:
        fprintf(f, "C 1 %d %d %.4f %.4f 0.6\n", it->role, it->filled, p[0].x, p[0].y);
        if (it->text) {
            fprintf(f, "T %.4f %.4f %d %.1f ", p[0].x, p[0].y, it->anchor, size);
            put_text(f, it->text);
        }
        break;
    case SCENE_TEXT:
        if (it->text) {
            fprintf(f, "T %.4f %.4f %d %.1f ", p[0].x, p[0].y, it->anchor, size);
            put_text(f, it->text);
        }
        break;
    default: break;
    }
}

static int dump_scenes(const char *path, double dpi)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    struct vehicle veh;
    vehicle_default(&veh);
    for (size_t i = 0; i < fig_count(); i++) {
        const struct fig_def *d = fig_at(i);
        if (!d->batch)
            continue;
        double v[FIG_MAX_PARAMS];
        fig_defaults(d, v);
        struct scene sc;
        scene_init(&sc, 0, 0);
        if (d->build(&veh, v, &sc)) {
            fclose(f);
            return -1;
        }
        fprintf(f, "F %s %.3f %.3f %.0f\n", d->id, sc.width_mm, sc.height_mm, dpi);
        for (size_t k = 0; k < sc.nitems; k++)
            dump_item(f, &sc, &sc.items[k]);
        scene_free(&sc);
    }
    return fclose(f);
}

/* Wall time of one run of argv (a full path), or -1 when it fails. */
static double run_once(const char *const *argv)
{
    double t0 = timing_now_ns();
    pid_t pid = fork();
    if (pid == 0) {
        execv(argv[0], (char *const *)argv);
        _exit(127);
    }
    int st = 0;
    if (pid < 0 || waitpid(pid, &st, 0) < 0 || !WIFEXITED(st) || WEXITSTATUS(st) != 0)
        return -1;
    return timing_now_ns() - t0;
}

int main(void)
{
    if (access(PYTHON, X_OK) != 0 ||
        system(PYTHON " -c 'import matplotlib' >/dev/null 2>&1") != 0) {
        printf("bench  matplotlib comparison: skipped (no python3-matplotlib; make deps)\n");
        return 0;
    }
    char *dir = make_temp_dir();
    char scenes[600], out_r[600], out_m[600];
    snprintf(scenes, sizeof scenes, "%s/scenes.txt", dir);
    snprintf(out_r, sizeof out_r, "%s/rollab", dir);
    snprintf(out_m, sizeof out_m, "%s/mpl", dir);
    if (dump_scenes(scenes, 300) || mkdir(out_m, 0755)) {
        fprintf(stderr, "bench: cannot dump the scenes\n");
        return 1;
    }
    const char *rollab[] = {ROLLAB_BIN, "figures", "--out", out_r, "--dpi", "300", "--quiet", NULL};
    const char *mpl[] = {PYTHON, ROLLAB_SRCDIR "/tests/matplotlib_figures.py", scenes, out_m, NULL};
    /* one run of each first, not timed: the first run after a build reads the new
     * binaries and the fonts from disk (python its modules), which no later run does */
    if (run_once(rollab) < 0 || run_once(mpl) < 0) {
        fprintf(stderr, "bench: a run failed\n");
        return 1;
    }
    double tr[RUNS], tm[RUNS];
    for (int r = 0; r < RUNS; r++) {
        tr[r] = run_once(rollab);
        tm[r] = run_once(mpl);
        if (tr[r] < 0 || tm[r] < 0) {
            fprintf(stderr, "bench: a run failed (%s)\n", tr[r] < 0 ? "rollab" : "matplotlib");
            return 1;
        }
    }
    double mr = timing_median(tr, RUNS), mm = timing_median(tm, RUNS);
    timing_report("all batch figures 300 dpi: rollab figures", mr, 0, RUNS);
    timing_report("the same display lists: matplotlib", mm, 0, RUNS);
    printf("bench  %-44s %10.1fx  (target >= 30x)\n", "ratio matplotlib / rollab", mm / mr);
    if (getenv("ROLLAB_BENCH_KEEP")) /* to look at both sets of figures */
        printf("bench  both sets of figures kept in %s\n", dir);
    else
        rm_rf(dir);
    free(dir);
    return 0;
}
