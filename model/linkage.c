/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
#include "linkage.h"

#include <math.h>

/* Small planar helpers: p2 is (y, z). */
static inline struct point2 p2(double y, double z)
{
    return (struct point2){y, z};
}
static inline struct point2 sub(struct point2 a, struct point2 b)
{
    return p2(a.y - b.y, a.z - b.z);
}
static inline struct point2 add(struct point2 a, struct point2 b)
{
    return p2(a.y + b.y, a.z + b.z);
}
static inline struct point2 scale(struct point2 a, double s)
{
    return p2(a.y * s, a.z * s);
}
static inline double dot(struct point2 a, struct point2 b)
{
    return a.y * b.y + a.z * b.z;
}
static inline double cross(struct point2 a, struct point2 b)
{
    return a.y * b.z - a.z * b.y;
}
/* d/dangle of Rot(angle) v at angle 0: a quarter turn about +x. */
static inline struct point2 perp(struct point2 a)
{
    return p2(-a.z, a.y);
}
static inline struct point2 rot(struct point2 a, double c, double s)
{
    return p2(a.y * c - a.z * s, a.y * s + a.z * c);
}
static inline double norm(struct point2 a)
{
    return sqrt(a.y * a.y + a.z * a.z); /* hypot is slow; these are metres */
}

static bool finite2(struct point2 p)
{
    return isfinite(p.y) && isfinite(p.z);
}

/* Lengths below this (m) count as coincident points. */
#define LINKAGE_EPS_LEN 1e-6

/* Meeting point of p1 + s u1 and p2 + s u2; at infinity the direction u1. */
static void meet(struct linkage_state *st, struct point2 p1, struct point2 u1, struct point2 q,
                 struct point2 u2)
{
    double den = cross(u1, u2);
    double n1 = norm(u1), n2 = norm(u2);

    if (fabs(den) <= 1e-12 * n1 * n2) {
        st->C_at_infinity = true;
        st->C_dir[0] = u1.y / n1;
        st->C_dir[1] = u1.z / n1;
        st->C = p2(0, 0);
        return;
    }
    st->C_at_infinity = false;
    st->C_dir[0] = st->C_dir[1] = 0;
    st->C = add(p1, scale(u1, cross(sub(q, p1), u2) / den));
}

/* --- the layouts' own steps (named in the table of model/vehicle.c) --------------- */

enum rb_status linkage_init_swing_arm(const struct axle_params *a, struct linkage *k)
{
    k->A = k->B0 = k->ref0 = a->pivot;
    return norm(sub(k->contact0, k->A)) < LINKAGE_EPS_LEN ? RB_ENOSOLUTION : RB_OK;
}

enum rb_status linkage_init_double_wishbone(const struct axle_params *a, struct linkage *k)
{
    k->A = a->lower_inner;
    k->B0 = k->ref0 = a->lower_outer;
    k->E = a->upper_inner;
    k->D0 = a->upper_outer;
    k->r_lower = norm(sub(k->B0, k->A));
    k->r_upper = norm(sub(k->D0, k->E));
    k->r_carrier = norm(sub(k->D0, k->B0));
    if (k->r_lower < LINKAGE_EPS_LEN || k->r_upper < LINKAGE_EPS_LEN ||
        k->r_carrier < LINKAGE_EPS_LEN || norm(sub(k->E, k->B0)) < LINKAGE_EPS_LEN)
        return RB_ENOSOLUTION;
    /* which of the two closures the reference is; zero means a toggle */
    double c = cross(sub(k->E, k->B0), sub(k->D0, k->B0));
    if (fabs(c) < 1e-9 * k->r_carrier * norm(sub(k->E, k->B0)))
        return RB_ENOSOLUTION;
    k->branch = c > 0 ? 1 : -1;
    return RB_OK;
}

enum rb_status linkage_init_macpherson(const struct axle_params *a, struct linkage *k)
{
    k->A = a->lower_inner;
    k->B0 = k->ref0 = a->lower_outer;
    k->T = a->strut_top;
    k->S0 = a->strut_lower;
    k->r_lower = norm(sub(k->B0, k->A));
    struct point2 e = sub(k->T, k->S0);
    double n = norm(e);
    if (k->r_lower < LINKAGE_EPS_LEN || n < LINKAGE_EPS_LEN ||
        norm(sub(k->T, k->B0)) < LINKAGE_EPS_LEN)
        return RB_ENOSOLUTION;
    e = scale(e, 1 / n);
    k->alpha0 = atan2(e.z, e.y);
    k->e0 = e;
    k->c_strut = cross(sub(k->S0, k->B0), e);
    double along = dot(sub(k->T, k->B0), e);
    if (fabs(along) < LINKAGE_EPS_LEN)
        return RB_ENOSOLUTION;
    k->branch = along > 0 ? 1 : -1;
    return RB_OK;
}

/* The common end of a layout whose lower arm carries the carrier at B: the reference
 * point, and (full) the angle and the centre C where the lower-arm line meets the line
 * through line_p along line_u. */
static void finish_on_lower_arm(const struct linkage *k, struct point2 B, bool full,
                                struct point2 line_p, struct point2 line_u,
                                struct linkage_state *st)
{
    st->ref = B;
    st->lower_outer = B;
    if (full) {
        st->theta = atan2(st->sin_theta, st->cos_theta);
        meet(st, k->A, sub(B, k->A), line_p, line_u);
    }
}

enum rb_status linkage_place_swing_arm(const struct linkage *k, double cd, double sd, bool full,
                                       struct linkage_state *st)
{
    (void)full;
    st->theta = st->delta;
    st->cos_theta = cd;
    st->sin_theta = sd;
    st->ref = k->A;
    st->C = k->A;
    st->omega = 1;
    return RB_OK;
}

enum rb_status linkage_place_double_wishbone(const struct linkage *k, double cd, double sd,
                                             bool full, struct linkage_state *st)
{
    struct point2 B = add(k->A, rot(sub(k->B0, k->A), cd, sd));
    struct point2 be = sub(k->E, B);
    double dd = norm(be);
    if (dd > k->r_carrier + k->r_upper || dd < fabs(k->r_carrier - k->r_upper) || dd == 0)
        return RB_ENOSOLUTION;
    double r2 = k->r_carrier * k->r_carrier;
    double al = (r2 - k->r_upper * k->r_upper + dd * dd) / (2 * dd);
    double hh = r2 - al * al;
    struct point2 u = scale(be, 1 / dd);
    struct point2 D = add(B, add(scale(u, al), scale(perp(u), k->branch * sqrt(hh > 0 ? hh : 0))));
    struct point2 c0 = sub(k->D0, k->B0), c1 = sub(D, B);
    st->cos_theta = dot(c0, c1) / r2;
    st->sin_theta = cross(c0, c1) / r2;
    st->upper_outer = D;
    struct point2 vB = perp(sub(B, k->A)), de = sub(D, k->E);
    double den = dot(perp(c1), de);
    if (fabs(den) < 1e-12 * r2)
        return RB_ERANGE; /* toggle: the upper arm and the carrier are aligned */
    st->omega = -dot(vB, de) / den;
    finish_on_lower_arm(k, B, full, k->E, de, st);
    return RB_OK;
}

enum rb_status linkage_place_macpherson(const struct linkage *k, double cd, double sd, bool full,
                                        struct linkage_state *st)
{
    struct point2 B = add(k->A, rot(sub(k->B0, k->A), cd, sd));
    struct point2 d = sub(k->T, B);
    double dl = norm(d);
    double x = k->c_strut / dl;
    if (dl < LINKAGE_EPS_LEN || fabs(x) >= 1)
        return RB_ENOSOLUTION;
    struct point2 dh = scale(d, 1 / dl);
    double cx = k->branch * sqrt(1 - x * x);
    struct point2 e = add(scale(dh, cx), scale(perp(dh), x));
    /* the rotation taking the strut axis at reference, e0, to e */
    st->cos_theta = dot(k->e0, e);
    st->sin_theta = cross(k->e0, e);
    struct point2 n = perp(e), vB = perp(sub(B, k->A));
    double den = dot(perp(d), n);
    if (fabs(den) < 1e-12 * dl)
        return RB_ERANGE;
    st->omega = -dot(vB, n) / den;
    finish_on_lower_arm(k, B, full, k->T, n, st);
    if (full)
        st->strut_lower = add(B, rot(sub(k->S0, k->B0), st->cos_theta, st->sin_theta));
    return RB_OK;
}

/* --- common to every layout -------------------------------------------------------- */

enum rb_status linkage_init(const struct axle_params *a, struct linkage *out)
{
    struct linkage k = {.layout = a->layout};
    const struct vehicle_layout *d = vehicle_layout(a->layout);

    if (!(a->t > 0) || !isfinite(a->t) || !(a->tyre_radius > 0) || !isfinite(a->tyre_radius) ||
        !isfinite(a->static_camber) || fabs(a->static_camber) >= M_PI / 4 || !d)
        return RB_EINVAL;
    k.radius = a->tyre_radius;
    k.contact0 = p2(a->t / 2, 0);
    k.up0 = p2(sin(a->static_camber), cos(a->static_camber));
    k.centre0 = add(k.contact0, scale(k.up0, k.radius));
    for (int i = 0; i < d->npoints; i++)
        if (!finite2(vehicle_hardpoint_of(a, &d->point[i])))
            return RB_EINVAL;
    enum rb_status rs = d->init(a, &k);
    if (rs)
        return rs;
    *out = k;
    return RB_OK;
}

/* Place the carrier for delta.  The Newton loop only needs the carrier's rotation and
 * rate (`full` false); the angle itself, the IC and the strut point come at the end. */
static enum rb_status place(const struct linkage *k, double delta, bool full,
                            struct linkage_state *out)
{
    struct linkage_state st = {.delta = delta};
    const struct vehicle_layout *d = vehicle_layout(k->layout);

    if (!isfinite(delta))
        return RB_EINVAL;
    if (fabs(delta) > LINKAGE_MAX_ARM)
        return RB_ERANGE;
    if (!d)
        return RB_EINVAL;
    enum rb_status rs = d->place(k, cos(delta), sin(delta), full, &st);
    if (rs)
        return rs;
    *out = st;
    return RB_OK;
}

enum rb_status linkage_place(const struct linkage *k, double delta, struct linkage_state *out)
{
    return place(k, delta, true, out);
}

struct point2 linkage_carrier_point(const struct linkage *k, const struct linkage_state *s,
                                    struct point2 p0)
{
    return add(s->ref, rot(sub(p0, k->ref0), s->cos_theta, s->sin_theta));
}

/* Road z of the contact point and its derivative with respect to delta. */
static void contact_height(const struct linkage *k, const struct linkage_state *s, double cp,
                           double sp, double oz, double *f, double *df)
{
    struct point2 P = linkage_carrier_point(k, s, k->contact0);
    /* velocity per unit delta of the carrier point at P, body frame */
    struct point2 v = add(perp(sub(s->ref, k->A)), scale(perp(sub(P, s->ref)), s->omega));
    *f = oz + sp * P.y + cp * P.z;
    *df = sp * v.y + cp * v.z;
}

enum rb_status linkage_solve(const struct linkage *k, double phi, struct point2 o, double delta0,
                             struct linkage_state *out)
{
    if (!isfinite(phi))
        return RB_EINVAL;
    return linkage_solve_cs(k, cos(phi), sin(phi), o, delta0, out);
}

enum rb_status linkage_solve_cs(const struct linkage *k, double cp, double sp, struct point2 o,
                                double delta0, struct linkage_state *out)
{
    double delta = delta0;
    struct linkage_state st;
    enum rb_status rs;

    if (!isfinite(cp) || !isfinite(sp) || !finite2(o) || !isfinite(delta0))
        return RB_EINVAL;
    rs = place(k, delta, false, &st);
    if (rs)
        return rs;
    for (int it = 0; it < 60; it++) {
        double f, df, next = delta;
        contact_height(k, &st, cp, sp, o.z, &f, &df);
        bool done = fabs(f) <= 1e-12;
        if (!done) {
            if (!(fabs(df) > 1e-9))
                return RB_ERANGE; /* the contact cannot move vertically: end of travel */
            double step = -f / df;
            if (step > 0.25)
                step = 0.25;
            if (step < -0.25)
                step = -0.25;
            next = delta + step;
            if (next > LINKAGE_MAX_ARM || next < -LINKAGE_MAX_ARM) {
                if (fabs(delta) >= LINKAGE_MAX_ARM)
                    return RB_ERANGE;
                next = next > 0 ? LINKAGE_MAX_ARM : -LINKAGE_MAX_ARM;
            }
            /* Newton converges quadratically: after a step this small the height error is
             * of the order of its square, far below a picometre */
            done = fabs(step) < 1e-9;
        }
        if (done) {
            if ((rs = place(k, next, true, out)))
                return rs;
            /* the wheel must still stand up: its plane's up vector has z > 0 */
            struct point2 up = rot(k->up0, out->cos_theta, out->sin_theta);
            return sp * up.y + cp * up.z > 0 ? RB_OK : RB_ERANGE;
        }
        /* back off towards the last assembled state when the links cannot reach */
        struct linkage_state trial;
        int halvings = 0;
        while ((rs = place(k, next, false, &trial)) != RB_OK) {
            if (rs == RB_EINVAL || ++halvings > 40)
                return rs == RB_EINVAL ? rs : RB_ENOSOLUTION;
            next = delta + (next - delta) / 2;
        }
        if (halvings > 0 && fabs(next - delta) < 1e-15)
            return RB_ENOSOLUTION;
        delta = next;
        st = trial;
    }
    return RB_EDIVERGE;
}
