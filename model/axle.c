/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
#include "axle.h"

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <string.h>

#include "linkage.h"

static inline struct point2 p2(double y, double z)
{
    return (struct point2){y, z};
}
static inline struct point2 mirror(struct point2 a)
{
    return p2(-a.y, a.z);
}
static inline struct point2 rot(struct point2 a, double c, double s)
{
    return p2(a.y * c - a.z * s, a.y * s + a.z * c);
}

/* q from the left wheel's C: the line P-C met with the centre line y = 0. */
static enum rb_status first_order_from_state(const struct axle_params *a,
                                             const struct linkage_state *st,
                                             struct axle_first_order *out)
{
    struct axle_first_order fo = {0};
    double half = a->t / 2;

    fo.C_at_infinity = st->C_at_infinity;
    if (st->C_at_infinity) {
        fo.C_dir[0] = st->C_dir[0];
        fo.C_dir[1] = st->C_dir[1];
        if (fabs(fo.C_dir[0]) < 1e-9)
            return RB_ENOSOLUTION; /* vertical parallel lines: the wheel cannot move up */
        fo.L = HUGE_VAL;
        fo.inv_L = 0;
        fo.b = HUGE_VAL;
        fo.q = -half * fo.C_dir[1] / fo.C_dir[0] + 0.0; /* no "-0" on screen */
        fo.camber_gain = 1;
        fo.camber_gain_body = 0;
    } else {
        fo.C = st->C;
        fo.L = half - st->C.y;
        fo.b = st->C.z;
        if (fabs(fo.L) < 1e-9)
            return RB_ENOSOLUTION; /* C right above P: no vertical wheel travel */
        fo.inv_L = 1 / fo.L;
        fo.q = fo.b * half / fo.L;
        fo.camber_gain = 1 - half * fo.inv_L;
        fo.camber_gain_body = -half * fo.inv_L;
    }
    fo.M = p2(0, fo.q);
    *out = fo;
    return RB_OK;
}

enum rb_status axle_first_order(const struct axle_params *a, struct axle_first_order *out)
{
    struct linkage k;
    struct linkage_state st;
    enum rb_status rs;

    if (!a || !out)
        return RB_EINVAL;
    if ((rs = linkage_init(a, &k)) || (rs = linkage_place(&k, 0, &st)))
        return rs;
    return first_order_from_state(a, &st, out);
}

enum rb_status axle_no_roll_height(const struct axle_params *a, double *q)
{
    struct axle_first_order fo;
    enum rb_status rs = axle_first_order(a, &fo);
    if (rs == RB_OK)
        *q = fo.q;
    return rs;
}

static enum rb_status about_from_q(double q, enum axle_about about, double about_height,
                                   struct point2 about_point, struct point2 *out)
{
    switch (about) {
    case AXLE_ABOUT_M: *out = p2(0, q); break;
    case AXLE_ABOUT_T: *out = p2(0, q + AXLE_T_ABOVE_M); break;
    case AXLE_ABOUT_B: *out = p2(0, q - AXLE_B_BELOW_M); break;
    case AXLE_ABOUT_HEIGHT:
        if (!isfinite(about_height))
            return RB_EINVAL;
        *out = p2(0, about_height);
        break;
    case AXLE_ABOUT_POINT:
        if (!isfinite(about_point.y) || !isfinite(about_point.z))
            return RB_EINVAL;
        *out = about_point;
        break;
    default: return RB_EINVAL;
    }
    return RB_OK;
}

enum rb_status axle_about_point(const struct axle_params *a, enum axle_about about,
                                double about_height, struct point2 about_point, struct point2 *out)
{
    double q = 0;
    if (about == AXLE_ABOUT_M || about == AXLE_ABOUT_T || about == AXLE_ABOUT_B) {
        enum rb_status rs = axle_no_roll_height(a, &q);
        if (rs)
            return rs;
    }
    return about_from_q(q, about, about_height, about_point, out);
}

/* Solve one wheel of the LEFT-wheel problem (the right wheel comes mirrored) and fill
 * its pose in the frame of that problem. */
static enum rb_status solve_wheel(const struct axle_params *a, const struct linkage *k, double phi,
                                  double cp, double sp, struct point2 o, double delta0,
                                  struct axle_wheel_pose *w)
{
    struct linkage_state st;
    enum rb_status rs = linkage_solve_cs(k, cp, sp, o, delta0, &st);
    if (rs)
        return rs;

#define TO_ROAD(p)                                                                                 \
    (struct point2)                                                                                \
    {                                                                                              \
        o.y + cp *(p).y - sp *(p).z, o.z + sp *(p).y + cp *(p).z                                   \
    }
    struct point2 P = linkage_carrier_point(k, &st, k->contact0);
    struct point2 W = linkage_carrier_point(k, &st, k->centre0);
    struct point2 up = rot(rot(k->up0, st.cos_theta, st.sin_theta), cp, sp);
    struct point2 Wr = TO_ROAD(W);

    w->contact = TO_ROAD(P);
    w->contact.z = 0; /* exact to the solver tolerance; keep printed values clean */
    w->centre = Wr;
    w->tyre_top = p2(Wr.y + k->radius * up.y, Wr.z + k->radius * up.z);
    w->camber_body = a->static_camber - st.theta;
    w->camber = a->static_camber - (st.theta + phi);
    w->travel = W.z - k->centre0.z;
    w->arm_angle = st.delta;
    w->carrier_angle = st.theta;
    w->ic_at_infinity = st.C_at_infinity;
    if (st.C_at_infinity) {
        struct point2 d = rot(p2(st.C_dir[0], st.C_dir[1]), cp, sp);
        w->ic = p2(0, 0);
        w->ic_dir[0] = d.y;
        w->ic_dir[1] = d.z;
    } else {
        w->ic = TO_ROAD(st.C);
        w->ic_dir[0] = w->ic_dir[1] = 0;
    }
    w->pivot = w->lower_inner = w->lower_outer = w->upper_inner = w->upper_outer = p2(0, 0);
    w->strut_top = w->strut_lower = p2(0, 0);
    const struct vehicle_layout *d = vehicle_layout(a->layout);
    for (int i = 0; d && i < d->npoints; i++) {
        const struct vehicle_hardpoint *h = &d->point[i];
        /* body points as given, carrier points where the solver moved them */
        struct point2 b =
            h->on_body ? vehicle_hardpoint_of(a, h)
                       : *(const struct point2 *)(const void *)((const char *)&st + h->moved);
        *(struct point2 *)(void *)((char *)w + h->pose) = TO_ROAD(b);
    }
#undef TO_ROAD
    return RB_OK;
}

static void mirror_wheel(struct axle_wheel_pose *w)
{
    w->contact = mirror(w->contact);
    w->centre = mirror(w->centre);
    w->tyre_top = mirror(w->tyre_top);
    w->ic = mirror(w->ic);
    w->ic_dir[0] = -w->ic_dir[0];
    w->pivot = mirror(w->pivot);
    w->lower_inner = mirror(w->lower_inner);
    w->lower_outer = mirror(w->lower_outer);
    w->upper_inner = mirror(w->upper_inner);
    w->upper_outer = mirror(w->upper_outer);
    w->strut_top = mirror(w->strut_top);
    w->strut_lower = mirror(w->strut_lower);
}

/* Where the lines P-C of the two wheels meet (road frame). */
static void migrated_centre(struct axle_pose *p)
{
    double u[2][2];
    for (int j = 0; j < 2; j++) {
        const struct axle_wheel_pose *w = &p->wheel[j];
        if (w->ic_at_infinity) {
            u[j][0] = w->ic_dir[0];
            u[j][1] = w->ic_dir[1];
        } else {
            u[j][0] = w->ic.y - w->contact.y;
            u[j][1] = w->ic.z - w->contact.z;
        }
    }
    double den = u[0][0] * u[1][1] - u[0][1] * u[1][0];
    double n0 = hypot(u[0][0], u[0][1]), n1 = hypot(u[1][0], u[1][1]);
    if (fabs(den) <= 1e-12 * n0 * n1) {
        p->q_at_infinity = true;
        p->q_centre = p2(0, 0);
        return;
    }
    struct point2 a = p->wheel[0].contact, b = p->wheel[1].contact;
    double s = ((b.y - a.y) * u[1][1] - (b.z - a.z) * u[1][0]) / den;
    p->q_at_infinity = false;
    p->q_centre = p2(a.y + s * u[0][0], a.z + s * u[0][1]);
}

static void body_outline(const struct axle_params *a, struct axle_pose *p, double cp, double sp)
{
    double w = a->t / 4, zlo = HUGE_VAL, zhi = -HUGE_VAL;
    const struct point2 *in[VEHICLE_LAYOUT_MAX_POINTS + 1] = {NULL};
    const struct vehicle_layout *d = vehicle_layout(a->layout);
    int n = 0;
    for (int i = 0; d && i < d->npoints; i++)
        if (d->point[i].on_body)
            in[n++] = (const struct point2 *)(const void *)((const char *)a + d->point[i].param);
    for (int i = 0; in[i]; i++) {
        w = fmax(w, fabs(in[i]->y));
        zlo = fmin(zlo, in[i]->z);
        zhi = fmax(zhi, in[i]->z);
    }
    zlo -= 0.05;
    zhi = fmax(zhi + 0.05, zlo + 0.25);
    const struct point2 c[AXLE_BODY_OUTLINE_N] = {{-w, zlo}, {w, zlo}, {w, zhi}, {-w, zhi}};
    for (int i = 0; i < AXLE_BODY_OUTLINE_N; i++)
        p->body_outline[i] = p2(p->body_origin.y + cp * c[i].y - sp * c[i].z,
                                p->body_origin.z + sp * c[i].y + cp * c[i].z);
}

struct point2 axle_body_to_road(const struct axle_pose *p, struct point2 b)
{
    double cp = cos(p->phi), sp = sin(p->phi);
    return p2(p->body_origin.y + cp * b.y - sp * b.z, p->body_origin.z + sp * b.y + cp * b.z);
}

/* An axle's linkage and first-order values, which every pose of it starts from: kept
 * for the next call with the same parameters byte for byte (a sweep asks for
 * thousands of poses of one axle), so the same numbers as made afresh. */
struct axle_setup {
    bool valid;
    struct axle_params a;
    struct linkage k;
    struct axle_first_order fo;
};

/* The same parameters: the layout and every number after it (doubles only, so no
 * padding bytes are compared). */
static bool same_params(const struct axle_params *x, const struct axle_params *y)
{
    const size_t from = offsetof(struct axle_params, t);
    return x->layout == y->layout &&
           memcmp((const char *)x + from, (const char *)y + from, sizeof *x - from) == 0;
}

static enum rb_status setup_for(const struct axle_params *a, const struct linkage **k,
                                const struct axle_first_order **fo)
{
    static _Thread_local struct axle_setup kept;
    if (!kept.valid || !same_params(&kept.a, a)) {
        struct linkage_state st0;
        enum rb_status rs;
        kept.valid = false;
        if ((rs = linkage_init(a, &kept.k)) || (rs = linkage_place(&kept.k, 0, &st0)) ||
            (rs = first_order_from_state(a, &st0, &kept.fo)))
            return rs;
        memcpy(&kept.a, a, sizeof *a);
        kept.valid = true;
    }
    *k = &kept.k;
    *fo = &kept.fo;
    return RB_OK;
}

enum rb_status axle_pose(const struct axle_params *a, const struct axle_pose_in *in,
                         struct axle_pose *out)
{
    const struct linkage *k;
    const struct axle_first_order *fo;
    struct axle_pose p = {0};
    struct point2 R;
    enum rb_status rs;

    if (!a || !in || !out || !isfinite(in->phi) || !isfinite(in->heave))
        return RB_EINVAL;
    if (fabs(in->phi) > M_PI / 2)
        return RB_ERANGE;
    if ((rs = setup_for(a, &k, &fo)))
        return rs;
    if ((rs = about_from_q(fo->q, in->about, in->about_height, in->about_point, &R)))
        return rs;

    double cp = cos(in->phi), sp = sin(in->phi);
    /* road = o + Rot(phi) body, with R fixed and then lifted by the heave */
    struct point2 o = p2(R.y - (cp * R.y - sp * R.z), R.z - (sp * R.y + cp * R.z) + in->heave);

    p.phi = in->phi;
    p.heave = in->heave;
    p.body_origin = o;
    p.about_body = R;
    p.about = p2(R.y, R.z + in->heave);

    if ((rs = solve_wheel(a, k, in->phi, cp, sp, o, 0, &p.wheel[0])))
        return rs;
    /* the right wheel: the mirror image of a left wheel under the mirrored body pose.  Its
     * arm angle is, to first order in the roll, minus the left one: a good first guess
     * (with heave both move alike, so then start from rest) */
    double guess = in->heave == 0 ? -p.wheel[0].arm_angle : 0;
    if ((rs = solve_wheel(a, k, -in->phi, cos(-in->phi), sin(-in->phi), mirror(o), guess,
                          &p.wheel[1])))
        return rs;
    mirror_wheel(&p.wheel[1]);

    p.track = p.wheel[0].contact.y - p.wheel[1].contact.y;
    p.patch_mid_offset = (p.wheel[0].contact.y + p.wheel[1].contact.y) / 2 - p.about.y;
    migrated_centre(&p);
    body_outline(a, &p, cp, sp);
    *out = p;
    return RB_OK;
}

bool axle_motion_centre(double phi, struct point2 o, struct point2 *c)
{
    double cs = cos(phi), sn = sin(phi), det = 2.0 * (1.0 - cs);
    if (!(fabs(phi) > 1e-9) || !(det > 0))
        return false;
    c->y = ((1.0 - cs) * o.y - sn * o.z) / det;
    c->z = (sn * o.y + (1.0 - cs) * o.z) / det;
    return true;
}

enum rb_status axle_jacking_centre(const struct axle_params *a, double phi, double z,
                                   struct point2 *out)
{
    double q;
    enum rb_status rs;

    if (!isfinite(phi) || !isfinite(z))
        return RB_EINVAL;
    if ((rs = axle_no_roll_height(a, &q)))
        return rs;
    if (phi == 0) {
        if (z != 0)
            return RB_ERANGE;
        *out = p2(0, q);
        return RB_OK;
    }
    *out = p2(-z / phi, q);
    return RB_OK;
}

enum axle_about axle_about_from_step(double k)
{
    return k < -0.5 ? AXLE_ABOUT_B : k > 0.5 ? AXLE_ABOUT_T : AXLE_ABOUT_M;
}

const char *axle_about_name(enum axle_about about)
{
    static const char *const names[AXLE_ABOUT_COUNT] = {"M", "T", "B", "height", "point"};
    if ((unsigned)about >= AXLE_ABOUT_COUNT)
        return "?";
    return names[about];
}
