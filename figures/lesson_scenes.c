/* lesson_scenes.c - scenes that only the lessons show (not batch figures);
 * figures/registry.c appends these to its table.
 *
 *   "box-seq"  the box of Fig. 9.2 turned by any of the twelve three-axis
 *              sequences (eqs. 9.1, 9.5-9.8 and their relatives), pitch up to
 *              +-90 deg so that gimbal lock can be reached;
 *   "rates"    how far the first-order angular velocity (9.10) and the no-pitch
 *              form (9.12) stray from the exact (9.9), against the roll angle.
 */
#include "registry.h"

#include <math.h>
#include <stdio.h>

#include "axonometric.h"
#include "rotation.h"

#define DEG (M_PI / 180.0)

/* --- box-seq ----------------------------------------------------------- */

static const char *const seq_names[] = {"321", "313", "123", "132", "213", "231", "312",
                                        "121", "131", "212", "232", "323", NULL};

static const struct fig_param_spec p_box_seq[] = {
    {"psi", FIGP_NUMBER, 30, -180, 180, 5, "deg", NULL, "first angle (yaw ψ in 321)"},
    {"theta", FIGP_NUMBER, 10, -90, 90, 5, "deg", NULL, "second angle (pitch θ in 321)"},
    {"phi", FIGP_NUMBER, 15, -180, 180, 5, "deg", NULL, "third angle (roll φ in 321)"},
    {"seq", FIGP_CHOICE, 0, 0, 11, 1, "", seq_names, "the sequence of axes, 1 = i, 2 = j, 3 = k"},
};

static enum rb_status build_box_seq(const struct vehicle *veh, const double *val,
                                    struct scene *sc)
{
    (void)veh;
    sc->width_mm = 100;
    sc->height_mm = 80;
    int k = (int)lround(val[3]);
    if (k < 0 || k > 11)
        k = 0;
    struct rot_sequence seq;
    if (rot_sequence_parse(seq_names[k], &seq) != RB_OK)
        return RB_EINVAL;
    double ang[3] = {val[0] * DEG, val[1] * DEG, val[2] * DEG};
    struct mat3 R;
    rot_matrix(&seq, ang, &R);
    struct mat3 A = rot_mat_transpose(&R); /* rows of R: the body axes = columns of A */
    struct axo_view v;
    axo_init(&v, 35 * DEG, 22 * DEG, 26, (struct vec2){50, 38});
    static const double half[3] = {0.8, 0.5, 0.28};
    double zero[3] = {0, 0, 0};
    struct mat3 I = rot_mat_identity();
    axo_box(sc, &v, &A, zero, half, false);
    static const char *const l0[3] = {"<b>i</b><sub>0</sub>", "<b>j</b><sub>0</sub>",
                                      "<b>k</b><sub>0</sub>"};
    static const char *const l3[3] = {"<b>i</b><sub>3</sub>", "<b>j</b><sub>3</sub>",
                                      "<b>k</b><sub>3</sub>"};
    axo_frame(sc, &v, zero, &I, 1.35, l0, SCENE_THIN, ROLE_AXIS);
    axo_frame(sc, &v, zero, &A, 1.1, l3, SCENE_THICK, ROLE_HIGHLIGHT);
    char t[64];
    snprintf(t, sizeof t, "sequence (%c, %c, %c)", seq_names[k][0], seq_names[k][1],
             seq_names[k][2]);
    scene_text(sc, ROLE_TEXT, (struct vec2){4, 76}, t, SCENE_ANCHOR_SE);
    return scene_ok(sc) ? RB_OK : RB_ENOMEM;
}

static const struct fig_def fig_def_box_seq = {
    .id = "box-seq",
    .title = "A box turned by any three-axis sequence",
    .caption = "The box of Fig. 9.2 turned by three elemental rotations in a chosen order; "
               "with the middle angle at 90 degrees the first and last axes line up.",
    .book_figure = NULL,
    .batch = false,
    .params = p_box_seq,
    .nparams = sizeof p_box_seq / sizeof p_box_seq[0],
    .build = build_box_seq,
};

/* --- rates --------------------------------------------------------------- */

static const struct fig_param_spec p_rates[] = {
    {"theta", FIGP_NUMBER, 0, -45, 45, 1, "deg", NULL, "pitch angle θ"},
    {"phi", FIGP_NUMBER, 5, -45, 45, 1, "deg", NULL, "roll angle φ (the marker on the plot)"},
    {"psi_dot", FIGP_NUMBER, 20, -90, 90, 5, "deg/s", NULL, "yaw rate ψ̇"},
    {"theta_dot", FIGP_NUMBER, 0, -90, 90, 5, "deg/s", NULL, "pitch rate θ̇"},
    {"phi_dot", FIGP_NUMBER, 10, -90, 90, 5, "deg/s", NULL, "roll rate φ̇"},
    {"psi_ddot", FIGP_NUMBER, 0, -200, 200, 10, "deg/s^2", NULL, "yaw acceleration ψ̈"},
    {"theta_ddot", FIGP_NUMBER, 0, -200, 200, 10, "deg/s^2", NULL, "pitch acceleration θ̈"},
    {"phi_ddot", FIGP_NUMBER, 0, -200, 200, 10, "deg/s^2", NULL, "roll acceleration φ̈"},
};

/* Largest component error of (9.10) and (9.12) against (9.9), deg/s. */
static void rate_errors(double theta, double phi, const double rates[3], double *e10,
                        double *e12)
{
    double ang[3] = {0, theta, phi}, ex[3], li[3], np[3];
    rot_rates_321(ang, rates, ex);
    rot_rates_linear(ang, rates, li);
    rot_rates_no_pitch(ang, rates, np);
    *e10 = *e12 = 0;
    for (int i = 0; i < 3; i++) {
        *e10 = fmax(*e10, fabs(li[i] - ex[i]) / DEG);
        *e12 = fmax(*e12, fabs(np[i] - ex[i]) / DEG);
    }
}

/* A round number at or above x: 1, 2 or 5 times a power of ten. */
static double nice_ceil(double x)
{
    if (!(x > 0))
        return 1;
    double p = pow(10, floor(log10(x)));
    for (double m = 1; m <= 10; m = m < 2 ? 2 : m < 5 ? 5 : 10)
        if (m * p >= x * 0.999)
            return m * p;
    return 10 * p;
}

static enum rb_status build_rates(const struct vehicle *veh, const double *val,
                                  struct scene *sc)
{
    (void)veh;
    sc->width_mm = 110;
    sc->height_mm = 80;
    const double x0 = 16, x1 = 104, y0 = 14, y1 = 70, range = 45;
    double theta = val[0] * DEG, phi = fabs(val[1]);
    double rates[3] = {val[2] * DEG, val[3] * DEG, val[4] * DEG};
    enum { N = 46 };
    struct vec2 c10[N], c12[N];
    double e10[N], e12[N], top = 0;
    for (int i = 0; i < N; i++) {
        double a = range * i / (N - 1);
        rate_errors(theta, a * DEG, rates, &e10[i], &e12[i]);
        top = fmax(top, fmax(e10[i], e12[i]));
    }
    top = nice_ceil(top > 0 ? top : 1);
    for (int i = 0; i < N; i++) {
        double x = x0 + (x1 - x0) * i / (N - 1);
        c10[i] = (struct vec2){x, y0 + (y1 - y0) * e10[i] / top};
        c12[i] = (struct vec2){x, y0 + (y1 - y0) * e12[i] / top};
    }
    scene_line(sc, SCENE_THIN, ROLE_AXIS, (struct vec2){x0, y0}, (struct vec2){x1, y0});
    scene_line(sc, SCENE_THIN, ROLE_AXIS, (struct vec2){x0, y0}, (struct vec2){x0, y1});
    char t[64];
    for (int k = 0; k <= 3; k++) {
        double x = x0 + (x1 - x0) * k / 3;
        scene_line(sc, SCENE_THIN, ROLE_AXIS, (struct vec2){x, y0}, (struct vec2){x, y0 - 1.5});
        snprintf(t, sizeof t, "%d", 15 * k);
        scene_text(sc, ROLE_TEXT, (struct vec2){x, y0 - 2}, t, SCENE_ANCHOR_S);
    }
    for (int k = 0; k <= 2; k++) {
        double y = y0 + (y1 - y0) * k / 2;
        scene_line(sc, SCENE_THIN, ROLE_AXIS, (struct vec2){x0, y}, (struct vec2){x0 - 1.5, y});
        snprintf(t, sizeof t, "%g", top * k / 2);
        scene_text(sc, ROLE_TEXT, (struct vec2){x0 - 2, y}, t, SCENE_ANCHOR_W);
    }
    scene_text(sc, ROLE_TEXT, (struct vec2){(x0 + x1) / 2, 3}, "roll <i>φ</i> (°)",
               SCENE_ANCHOR_C);
    scene_text(sc, ROLE_TEXT, (struct vec2){x0, y1 + 3}, "largest error of <i>p q r</i> (°/s)",
               SCENE_ANCHOR_NE);
    scene_polyline(sc, SCENE_THICK, ROLE_PLOT_1, c10, N);
    scene_polyline(sc, SCENE_THICK, ROLE_PLOT_2, c12, N);
    scene_text(sc, ROLE_PLOT_1, c10[N - 1], "(9.10)", SCENE_ANCHOR_NW);
    scene_text(sc, ROLE_PLOT_2, c12[N - 1], "(9.12)", SCENE_ANCHOR_NW);
    if (phi <= range) {
        double x = x0 + (x1 - x0) * phi / range, a, b;
        rate_errors(theta, phi * DEG, rates, &a, &b);
        scene_line(sc, SCENE_HIDDEN, ROLE_HIGHLIGHT, (struct vec2){x, y0}, (struct vec2){x, y1});
        scene_point(sc, ROLE_PLOT_1, (struct vec2){x, y0 + (y1 - y0) * a / top}, NULL,
                    SCENE_ANCHOR_C);
        scene_point(sc, ROLE_PLOT_2, (struct vec2){x, y0 + (y1 - y0) * b / top}, NULL,
                    SCENE_ANCHOR_C);
    }
    return scene_ok(sc) ? RB_OK : RB_ENOMEM;
}

static const struct fig_def fig_def_rates = {
    .id = "rates",
    .title = "How good are the small-angle angular velocities?",
    .caption = "The largest component error of eqs. (9.10) and (9.12) against the exact "
               "eq. (9.9), as the roll angle grows; the dashed line marks the current roll.",
    .book_figure = NULL,
    .batch = false,
    .params = p_rates,
    .nparams = sizeof p_rates / sizeof p_rates[0],
    .build = build_rates,
};

const struct fig_def *const lesson_scene_defs[] = {&fig_def_box_seq, &fig_def_rates};
const size_t lesson_scene_count = sizeof lesson_scene_defs / sizeof lesson_scene_defs[0];
