/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* linkage.h - the front-view planar linkages of one wheel: swing arm, double
 * wishbone, MacPherson strut (Section 9.5.1, Fig. 9.5).
 *
 * Coordinates (y, z), y left, z up, metres; angles in radians about +x (forward).
 * The solver works on the LEFT wheel's hardpoints of struct axle_params (body frame
 * at reference); model/axle.c mirrors the body pose for the right wheel.
 *
 * One degree of freedom: the angle delta of the lower arm (the swing arm) relative
 * to the body, delta = 0 at reference.  For a given delta the carrier's position
 * follows in closed form:
 *   swing arm        carrier = arm, rotation delta about the pivot;
 *   double wishbone  lower outer joint on its circle, upper outer joint where the
 *                    upper-arm circle meets the carrier-length circle (branch kept);
 *   MacPherson       lower outer joint on its circle; the carrier's strut axis must
 *                    pass through the top mount: sin(alpha - beta) = c/|d|.
 * The instantaneous centre C of the carrier relative to the body is (docs/conventions.md §4)
 * the pivot, the meeting point of the two arm lines, or the meeting point of the
 * lower-arm line with the line through the top mount perpendicular to the strut.
 *
 * The body is placed in the road frame by a rigid motion road = o + Rot(phi) body;
 * linkage_solve() finds delta so the carrier's contact point has road z = 0 (bounded
 * Newton, analytic derivative dz/ddelta from the carrier's velocity).
 */
#ifndef ROLLAB_LINKAGE_H
#define ROLLAB_LINKAGE_H

#include <stdbool.h>

#include "status.h"
#include "vehicle.h"

/* The arm may turn at most this far from reference (rad, about 70 deg). */
#define LINKAGE_MAX_ARM 1.22

/* The carrier placed for one delta, in the BODY frame. */
struct linkage_state {
    double delta;                /* arm angle, rad */
    double theta;                /* carrier rotation relative to the body, rad */
    double cos_theta, sin_theta; /* of theta, kept so placing needs no trigonometry */
    struct point2 ref;           /* carrier reference point: pivot (swing) or lower_outer */
    struct point2 lower_outer, upper_outer, strut_lower; /* moved carrier/arm points */
    struct point2 C; /* instantaneous centre carrier/body (when !C_at_infinity) */
    bool C_at_infinity;
    double C_dir[2]; /* unit direction of the parallel lines when at infinity */
    double omega;    /* dtheta/ddelta */
};

/* The reference geometry of one wheel, precomputed once (lengths, branch signs). */
struct linkage {
    enum susp_layout layout;
    struct point2 contact0; /* (t/2, 0) */
    struct point2 centre0;  /* W at reference */
    struct point2 up0;      /* unit wheel-plane direction at reference (sin g, cos g) */
    double radius;
    struct point2 A, B0;                /* lower inner (or pivot) and lower outer (or pivot) */
    struct point2 E, D0;                /* upper inner/outer (double wishbone) */
    struct point2 T, S0;                /* strut top mount and strut lower point (MacPherson) */
    double r_lower, r_upper, r_carrier; /* |B0-A|, |D0-E|, |D0-B0| */
    double branch;                      /* +-1: which circle intersection / asin branch */
    struct point2 e0;   /* MacPherson: unit strut axis at reference, carrier fixed */
    double alpha0;      /* MacPherson: angle of the strut axis at reference */
    double c_strut;     /* MacPherson: cross(S0 - B0, e0) */
    struct point2 ref0; /* the carrier reference point at reference: pivot or B0 */
};

/* Check the hardpoints and precompute.  RB_EINVAL for non-finite or non-positive
 * sizes, RB_ENOSOLUTION for coincident points (a zero-length link) or a linkage that
 * does not close at reference. */
enum rb_status linkage_init(const struct axle_params *a, struct linkage *out);

/* Place the carrier for the arm angle delta (body frame).  RB_ENOSOLUTION when the
 * links cannot reach at that delta; RB_ERANGE beyond LINKAGE_MAX_ARM. */
enum rb_status linkage_place(const struct linkage *k, double delta, struct linkage_state *out);

/* A carrier point given at reference (body frame) moved to the state s. */
struct point2 linkage_carrier_point(const struct linkage *k, const struct linkage_state *s,
                                    struct point2 p0);

/* Solve for delta: the contact point's road z is 0 when the body is placed by
 * road = o + Rot(phi) body.  delta0 is the first guess.  Statuses as axle_pose(). */
enum rb_status linkage_solve(const struct linkage *k, double phi, struct point2 o, double delta0,
                             struct linkage_state *out);
/* The same with cp = cos(phi) and sp = sin(phi) given (a caller that has them). */
enum rb_status linkage_solve_cs(const struct linkage *k, double cp, double sp, struct point2 o,
                                double delta0, struct linkage_state *out);

/* The layouts' own steps, named in the layout table (model/vehicle.h): the check and
 * precomputation of the reference after linkage_init's common checks (every hardpoint
 * finite), and the carrier placed for the arm angle (cd, sd its cosine and sine;
 * st->delta set; `full` adds the angle theta, C and the moved strut point, which the
 * Newton steps do not need).  A new layout adds its pair here. */
enum rb_status linkage_init_swing_arm(const struct axle_params *a, struct linkage *k);
enum rb_status linkage_init_double_wishbone(const struct axle_params *a, struct linkage *k);
enum rb_status linkage_init_macpherson(const struct axle_params *a, struct linkage *k);
enum rb_status linkage_place_swing_arm(const struct linkage *k, double cd, double sd, bool full,
                                       struct linkage_state *st);
enum rb_status linkage_place_double_wishbone(const struct linkage *k, double cd, double sd,
                                             bool full, struct linkage_state *st);
enum rb_status linkage_place_macpherson(const struct linkage *k, double cd, double sd, bool full,
                                        struct linkage_state *st);

#endif
