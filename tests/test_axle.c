/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* test_axle.c - axle roll kinematics (model/axle.h): the first-order quantities of
 * Section 9.5.1 against finite differences of the exact pose, the limiting cases of
 * docs/conventions.md §5, jacking as one rotation about Q_z, and the patch asymmetry. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "assert_near.h"
#include "axle.h"

#define DEG (M_PI / 180)
/* finite-difference step (rad) and the tolerance of a central difference with it:
 * the error is O(h^2) times third derivatives of order 1, far below 1e-6 */
#define FD_H   1e-4
#define FD_TOL 1e-6

static void layout_axle(enum susp_layout l, struct axle_params *a)
{
    struct vehicle v;
    vehicle_default(&v);
    vehicle_default_axle(&v.front, l, a);
}

static struct axle_pose pose_at(const struct axle_params *a, double phi, enum axle_about about,
                                double heave)
{
    struct axle_pose_in in = {.phi = phi, .about = about, .heave = heave};
    struct axle_pose p;
    assert_int_equal(axle_pose(a, &in, &p), RB_OK);
    return p;
}

/* Delta gamma of eq. 9.52 per wheel: a rotation about +x (left: minus its camber change) */
static double dgamma(const struct axle_params *a, const struct axle_pose *p, int j)
{
    return j == 0 ? a->static_camber - p->wheel[0].camber : p->wheel[1].camber - a->static_camber;
}

/* The line intersection written out independently of the model: q from C. */
static double q_from_c(double t, struct point2 C)
{
    /* line from P = (t/2, 0) through C, evaluated at y = 0 */
    return C.z * (0 - t / 2) / (C.y - t / 2);
}

static void test_reference_pose(void **state)
{
    (void)state;
    for (int l = 0; l < SUSP_LAYOUT_COUNT; l++) {
        struct axle_params a;
        layout_axle(l, &a);
        struct axle_pose p = pose_at(&a, 0, AXLE_ABOUT_M, 0);
        /* at reference: contacts at +-t/2, static camber, no travel (1e-12 m) */
        assert_near(p.wheel[0].contact.y, a.t / 2, 1e-12);
        assert_true(fabs(p.wheel[1].contact.y + a.t / 2) < 1e-12);
        assert_near(p.track, a.t, 1e-12);
        for (int j = 0; j < 2; j++) {
            assert_near(p.wheel[j].camber, a.static_camber, 1e-12);
            assert_near(p.wheel[j].camber_body, a.static_camber, 1e-12);
            assert_true(fabs(p.wheel[j].travel) < 1e-12);
            /* the wheel centre is R above the contact along the cambered wheel plane */
            double sgn = j == 0 ? 1 : -1;
            assert_near(p.wheel[j].centre.y, sgn * (a.t / 2 + a.tyre_radius * sin(a.static_camber)),
                        1e-12);
            assert_near(p.wheel[j].centre.z, a.tyre_radius * cos(a.static_camber), 1e-12);
        }
    }
}

static void test_first_order_closed_form(void **state)
{
    (void)state;
    for (int l = 0; l < SUSP_LAYOUT_COUNT; l++) {
        struct axle_params a;
        struct axle_first_order fo;
        layout_axle(l, &a);
        assert_int_equal(axle_first_order(&a, &fo), RB_OK);
        assert_false(fo.C_at_infinity);
        double q = q_from_c(a.t, fo.C);
        assert_near(fo.q, q, 1e-12);
        assert_near(fo.camber_gain, (1 - fo.q / fo.b), 1e-12);
        assert_near(fo.L, (a.t / 2 - fo.C.y), 1e-12);
        assert_true(fo.M.y == 0 && fabs(fo.M.z - fo.q) < 1e-15);
    }
    /* the swing arm's C is its pivot */
    struct axle_params a;
    struct axle_first_order fo;
    layout_axle(SUSP_SWING_ARM, &a);
    assert_int_equal(axle_first_order(&a, &fo), RB_OK);
    assert_true(fabs(fo.C.y - a.pivot.y) < 1e-15 && fabs(fo.C.z - a.pivot.z) < 1e-15);
    /* double wishbone: C from the two arm lines, intersected here by Cramer's rule */
    layout_axle(SUSP_DOUBLE_WISHBONE, &a);
    assert_int_equal(axle_first_order(&a, &fo), RB_OK);
    {
        double u1y = a.lower_outer.y - a.lower_inner.y, u1z = a.lower_outer.z - a.lower_inner.z;
        double u2y = a.upper_outer.y - a.upper_inner.y, u2z = a.upper_outer.z - a.upper_inner.z;
        double ry = a.upper_inner.y - a.lower_inner.y, rz = a.upper_inner.z - a.lower_inner.z;
        double s = (ry * u2z - rz * u2y) / (u1y * u2z - u1z * u2y);
        assert_near(fo.C.y, (a.lower_inner.y + s * u1y), 1e-12);
        assert_near(fo.C.z, (a.lower_inner.z + s * u1z), 1e-12);
    }
    /* MacPherson: the lower-arm line meets the normal to the strut through the top mount */
    layout_axle(SUSP_MACPHERSON, &a);
    assert_int_equal(axle_first_order(&a, &fo), RB_OK);
    {
        double ey = a.strut_top.y - a.strut_lower.y, ez = a.strut_top.z - a.strut_lower.z;
        /* C - T is perpendicular to the strut axis */
        assert_true(fabs((fo.C.y - a.strut_top.y) * ey + (fo.C.z - a.strut_top.z) * ez) < 1e-12);
        /* and C is on the lower-arm line */
        double u1y = a.lower_outer.y - a.lower_inner.y, u1z = a.lower_outer.z - a.lower_inner.z;
        assert_near((fo.C.y - a.lower_inner.y) * u1z, (fo.C.z - a.lower_inner.z) * u1y, 1e-12);
    }
}

/* For each layout: the camber gain of eq. 9.52 equals the finite difference of the exact
 * pose, for both wheels and whatever point the body rolls about. */
static void check_camber_gain(const struct axle_params *a)
{
    struct axle_first_order fo;
    assert_int_equal(axle_first_order(a, &fo), RB_OK);
    for (int about = AXLE_ABOUT_M; about <= AXLE_ABOUT_B; about++) {
        struct axle_pose pp = pose_at(a, FD_H, about, 0), pm = pose_at(a, -FD_H, about, 0);
        for (int j = 0; j < 2; j++) {
            double fd = (dgamma(a, &pp, j) - dgamma(a, &pm, j)) / (2 * FD_H);
            assert_near(fd, fo.camber_gain, FD_TOL);
            double fdb =
                -((j == 0 ? -1 : 1) * (pp.wheel[j].camber_body - pm.wheel[j].camber_body)) /
                (2 * FD_H);
            /* relative to the body: -q/b, i.e. camber_gain - 1 */
            assert_near(-fdb, (fo.camber_gain - 1), FD_TOL);
        }
    }
}

static void test_camber_gain_fd(void **state)
{
    (void)state;
    for (int l = 0; l < SUSP_LAYOUT_COUNT; l++) {
        struct axle_params a;
        layout_axle(l, &a);
        check_camber_gain(&a);
    }
}

/* Rolling about M_i the contacts do not move to first order: M_i is where the body's
 * instantaneous centre relative to the road is (= Q_i); and the migrated Q tends to M_i. */
static void test_body_ic_is_q(void **state)
{
    (void)state;
    for (int l = 0; l < SUSP_LAYOUT_COUNT; l++) {
        struct axle_params a;
        struct axle_first_order fo;
        layout_axle(l, &a);
        assert_int_equal(axle_first_order(&a, &fo), RB_OK);
        struct axle_pose pp = pose_at(&a, FD_H, AXLE_ABOUT_M, 0);
        struct axle_pose pm = pose_at(&a, -FD_H, AXLE_ABOUT_M, 0);
        for (int j = 0; j < 2; j++)
            assert_true(fabs(pp.wheel[j].contact.y - pm.wheel[j].contact.y) / (2 * FD_H) < FD_TOL);
        /* rolling about any other body point R moves them: the body point at M then moves
         * by phi-dot perp(M - R) = phi-dot (z_R - q, -y_R).  The lateral part carries both
         * contacts along; the vertical part (a lift -y_R phi-dot) turns each carrier about
         * its C by -lift/L, moving the left contact sideways by -lift b/L = -lift 2q/t and
         * the right one by the mirror image. */
        struct point2 R = {0.2, 0.9};
        struct axle_pose_in in = {.phi = FD_H, .about = AXLE_ABOUT_POINT, .about_point = R};
        struct axle_pose qp, qm;
        assert_int_equal(axle_pose(&a, &in, &qp), RB_OK);
        in.phi = -FD_H;
        assert_int_equal(axle_pose(&a, &in, &qm), RB_OK);
        for (int j = 0; j < 2; j++) {
            double vy = (qp.wheel[j].contact.y - qm.wheel[j].contact.y) / (2 * FD_H);
            double lift = -R.y, side = j == 0 ? 1 : -1;
            assert_near(vy, (R.z - fo.q - side * lift * 2 * fo.q / a.t), FD_TOL);
        }
        /* the migrated no-roll centre at a small roll is M_i (both in the road frame) */
        struct axle_pose p1 = pose_at(&a, 1e-6, AXLE_ABOUT_M, 0);
        assert_false(p1.q_at_infinity);
        assert_true(fabs(p1.q_centre.y) < 1e-3 && fabs(p1.q_centre.z - fo.q) < 1e-3);
    }
}

/* Rolling about T_i and B_i: the patches shift sideways by (z_R - q) phi relative to the
 * point rolled about; track, travel and camber are the same as about M_i to first order. */
static void test_patch_shift_t_b(void **state)
{
    (void)state;
    const double shift[3] = {0, AXLE_T_ABOVE_M, -AXLE_B_BELOW_M};
    for (int l = 0; l < SUSP_LAYOUT_COUNT; l++) {
        struct axle_params a;
        layout_axle(l, &a);
        double d_track[3], d_travel[3], d_cam[3];
        for (int about = AXLE_ABOUT_M; about <= AXLE_ABOUT_B; about++) {
            struct axle_pose pp = pose_at(&a, FD_H, about, 0), pm = pose_at(&a, -FD_H, about, 0);
            double fd = (pp.patch_mid_offset - pm.patch_mid_offset) / (2 * FD_H);
            assert_near(fd, shift[about], FD_TOL);
            d_track[about] = (pp.track - pm.track) / (2 * FD_H);
            d_travel[about] = (pp.wheel[0].travel - pm.wheel[0].travel) / (2 * FD_H);
            d_cam[about] = (pp.wheel[0].camber - pm.wheel[0].camber) / (2 * FD_H);
            /* the about point is where the body was pinned */
            struct point2 R;
            assert_int_equal(axle_about_point(&a, about, 0, (struct point2){0, 0}, &R), RB_OK);
            assert_true(fabs(pp.about.y - R.y) < 1e-15 && fabs(pp.about.z - R.z) < 1e-15);
        }
        for (int about = 1; about < 3; about++) {
            assert_near(d_track[about], d_track[0], FD_TOL);
            assert_near(d_travel[about], d_travel[0], FD_TOL);
            assert_near(d_cam[about], d_cam[0], FD_TOL);
        }
        /* the track does not change to first order at all (symmetry) */
        assert_true(fabs(d_track[0]) < FD_TOL);
    }
}

/* Roll phi about M_i plus a lift z = kappa phi is, to first order, one rotation about
 * Q_z = (-kappa, q): compare the contact and wheel-centre velocities along both paths. */
static void test_jacking_centre(void **state)
{
    (void)state;
    const double kappa[] = {0.5, -0.8};
    for (int l = 0; l < SUSP_LAYOUT_COUNT; l++) {
        struct axle_params a;
        struct axle_first_order fo;
        layout_axle(l, &a);
        assert_int_equal(axle_first_order(&a, &fo), RB_OK);
        for (size_t c = 0; c < 2; c++) {
            struct point2 Qz;
            assert_int_equal(axle_jacking_centre(&a, 0.1, 0.1 * kappa[c], &Qz), RB_OK);
            assert_true(fabs(Qz.y + kappa[c]) < 1e-15 && fabs(Qz.z - fo.q) < 1e-15);
            struct axle_pose_in hp = {.phi = FD_H, .about = AXLE_ABOUT_M, .heave = kappa[c] * FD_H};
            struct axle_pose_in hm = {
                .phi = -FD_H, .about = AXLE_ABOUT_M, .heave = -kappa[c] * FD_H};
            struct axle_pose_in rp = {.phi = FD_H, .about = AXLE_ABOUT_POINT, .about_point = Qz};
            struct axle_pose_in rm = {.phi = -FD_H, .about = AXLE_ABOUT_POINT, .about_point = Qz};
            struct axle_pose php, phm, prp, prm;
            assert_int_equal(axle_pose(&a, &hp, &php), RB_OK);
            assert_int_equal(axle_pose(&a, &hm, &phm), RB_OK);
            assert_int_equal(axle_pose(&a, &rp, &prp), RB_OK);
            assert_int_equal(axle_pose(&a, &rm, &prm), RB_OK);
            for (int j = 0; j < 2; j++) {
                double v1 = php.wheel[j].contact.y - phm.wheel[j].contact.y;
                double v2 = prp.wheel[j].contact.y - prm.wheel[j].contact.y;
                assert_true(fabs(v1 - v2) / (2 * FD_H) < FD_TOL);
                v1 = php.wheel[j].centre.z - phm.wheel[j].centre.z;
                v2 = prp.wheel[j].centre.z - prm.wheel[j].centre.z;
                assert_true(fabs(v1 - v2) / (2 * FD_H) < FD_TOL);
                v1 = php.wheel[j].camber - phm.wheel[j].camber;
                v2 = prp.wheel[j].camber - prm.wheel[j].camber;
                assert_true(fabs(v1 - v2) / (2 * FD_H) < FD_TOL);
                /* and a lifted body gives rebound on both wheels at the same rate */
            }
            /* lift alone: both wheels drop by the same amount (travel = -lift, to 1e-9) */
            struct axle_pose lift = pose_at(&a, 0, AXLE_ABOUT_M, 0.01);
            assert_near(lift.wheel[0].travel, lift.wheel[1].travel, 1e-12);
            assert_true(lift.wheel[0].travel < 0);
        }
    }
    struct axle_params a;
    struct point2 Qz;
    layout_axle(SUSP_MACPHERSON, &a);
    assert_int_equal(axle_jacking_centre(&a, 0, 0.01, &Qz), RB_ERANGE);
}

/* A swing axle pivoted on the centre line: C = Q, no camber change relative to the road,
 * exactly at any roll about M (the arm stays still while the body turns about the pivot). */
static void test_limit_swing_on_centre_line(void **state)
{
    (void)state;
    struct axle_params a;
    struct axle_first_order fo;
    layout_axle(SUSP_SWING_ARM, &a);
    a.pivot = (struct point2){0, 0.30};
    assert_int_equal(axle_first_order(&a, &fo), RB_OK);
    assert_near(fo.q, 0.30, 1e-12);
    assert_true(fabs(fo.camber_gain) < 1e-12);
    for (double deg = -8; deg <= 8; deg += 4) {
        struct axle_pose p = pose_at(&a, deg * DEG, AXLE_ABOUT_M, 0);
        for (int j = 0; j < 2; j++)
            assert_near(p.wheel[j].camber, a.static_camber, 1e-10);
        assert_near(p.track, a.t, 1e-10);
    }
    check_camber_gain(&a);
}

/* Parallel equal wishbones: the carrier translates, so the wheel keeps its camber to the
 * body and tilts with it by phi: Delta gamma = phi, C at infinity. */
static void test_limit_parallel_wishbones(void **state)
{
    (void)state;
    struct axle_params a;
    struct axle_first_order fo;
    layout_axle(SUSP_DOUBLE_WISHBONE, &a);
    a.lower_inner = (struct point2){0.30, 0.15};
    a.lower_outer = (struct point2){0.68, 0.15};
    a.upper_inner = (struct point2){0.30, 0.45};
    a.upper_outer = (struct point2){0.68, 0.45};
    assert_int_equal(axle_first_order(&a, &fo), RB_OK);
    assert_true(fo.C_at_infinity);
    assert_near(fo.camber_gain, 1, 1e-15);
    assert_true(fabs(fo.q) < 1e-12); /* horizontal arms: the line P-C is the road */
    assert_true(fo.inv_L == 0);
    for (double deg = -6; deg <= 6; deg += 3) {
        struct axle_pose p = pose_at(&a, deg * DEG, AXLE_ABOUT_M, 0);
        for (int j = 0; j < 2; j++) {
            assert_near(p.wheel[j].camber_body, a.static_camber, 1e-10);
            assert_near(dgamma(&a, &p, j), deg * DEG, 1e-10);
        }
    }
    check_camber_gain(&a);

    /* parallel but unequal, inclined arms: C at infinity along (1, 0.1), q = -0.1 t/2 */
    a.lower_inner = (struct point2){0.30, 0.15};
    a.lower_outer = (struct point2){0.70, 0.19};
    a.upper_inner = (struct point2){0.35, 0.45};
    a.upper_outer = (struct point2){0.68, 0.483};
    assert_int_equal(axle_first_order(&a, &fo), RB_OK);
    assert_true(fo.C_at_infinity);
    assert_near(fo.q, (-0.1 * a.t / 2), 1e-9);
    check_camber_gain(&a);
    struct axle_pose p = pose_at(&a, 0, AXLE_ABOUT_M, 0);
    assert_true(p.wheel[0].ic_at_infinity && p.wheel[1].ic_at_infinity);
    assert_false(p.q_at_infinity);
    assert_near(p.q_centre.z, fo.q, 1e-9);
}

/* C outboard of the wheel: L < 0, q/b < 0, the wheel tilts with the body by more than phi. */
static void test_limit_c_outboard(void **state)
{
    (void)state;
    struct axle_params a;
    struct axle_first_order fo;
    layout_axle(SUSP_DOUBLE_WISHBONE, &a);
    a.lower_inner = (struct point2){0.30, 0.10};
    a.lower_outer = (struct point2){0.70, 0.20};
    a.upper_inner = (struct point2){0.35, 0.50};
    a.upper_outer = (struct point2){0.68, 0.46};
    assert_int_equal(axle_first_order(&a, &fo), RB_OK);
    assert_false(fo.C_at_infinity);
    assert_true(fo.C.y > a.t / 2);
    assert_true(fo.L < 0 && fo.q / fo.b < 0);
    assert_true(fo.camber_gain > 1);
    assert_near(fo.q, q_from_c(a.t, fo.C), 1e-12);
    check_camber_gain(&a);
    struct axle_pose p = pose_at(&a, 6 * DEG, AXLE_ABOUT_M, 0);
    assert_true(dgamma(&a, &p, 0) > 6 * DEG && dgamma(&a, &p, 1) > 6 * DEG);
}

/* Rolling about M_i the patches stay symmetric about M_i to first order.  The mirror symmetry
 * of the axle makes the offset an odd function of phi, so its second-order term vanishes too:
 * what a drawing at 6 deg shows is the cubic term.  Computed, reported and bounded. */
static void test_patch_symmetry(void **state)
{
    (void)state;
    for (int l = 0; l < SUSP_LAYOUT_COUNT; l++) {
        struct axle_params a;
        layout_axle(l, &a);
        struct axle_pose p6 = pose_at(&a, 6 * DEG, AXLE_ABOUT_M, 0);
        struct axle_pose p3 = pose_at(&a, 3 * DEG, AXLE_ABOUT_M, 0);
        struct axle_pose n6 = pose_at(&a, -6 * DEG, AXLE_ABOUT_M, 0);
        double o6 = p6.patch_mid_offset, o3 = p3.patch_mid_offset;
        print_message("%-16s patch mid-point offset at 6 deg about M: %+.3f mm "
                      "(3 deg: %+.4f mm); track change %+.2f mm\n",
                      vehicle_layout_name(l), o6 * 1e3, o3 * 1e3, (p6.track - a.t) * 1e3);
        assert_true(fabs(o6) < 2e-3); /* under 2 mm: invisible in a drawing */
        assert_true(fabs(o6 + n6.patch_mid_offset) < 1e-12); /* odd in phi */
        if (fabs(o6) > 1e-9) {
            double ratio = o6 / o3; /* 8 for a cubic term */
            assert_true(ratio > 7 && ratio < 9);
        }
        /* the track change is even and second order: ratio 4 */
        double tr = (p6.track - a.t) / (p3.track - a.t);
        assert_true(tr > 3.7 && tr < 4.3);
    }
}

/* Each wheel's pose is consistent: contacts on the road at the tyre's lowest point,
 * the tyre segment of length 2R, the IC on the lines of the linkage. */
static void test_pose_consistency(void **state)
{
    (void)state;
    for (int l = 0; l < SUSP_LAYOUT_COUNT; l++) {
        struct axle_params a;
        double q;
        layout_axle(l, &a);
        assert_int_equal(axle_no_roll_height(&a, &q), RB_OK);
        for (double deg = -10; deg <= 10; deg += 2.5) {
            struct axle_pose p = pose_at(&a, deg * DEG, AXLE_ABOUT_T, 0.02);
            for (int j = 0; j < 2; j++) {
                const struct axle_wheel_pose *w = &p.wheel[j];
                double sg = j == 0 ? 1 : -1;
                /* wheel centre is R above the contact along the wheel plane at camber */
                double ey = w->centre.y - w->contact.y, ez = w->centre.z - w->contact.z;
                assert_near(hypot(ey, ez), a.tyre_radius, 1e-9);
                assert_true(fabs(atan2(sg * ey, ez) - w->camber) < 1e-9);
                assert_true(fabs(w->camber - w->camber_body + deg * DEG * sg) < 1e-12);
            }
            /* the body point rolled about ends up lifted by the heave */
            assert_near(p.about.z, (0.02 + AXLE_T_ABOVE_M + q), 1e-12);
            struct point2 r = axle_body_to_road(&p, p.about_body);
            assert_true(fabs(r.y - p.about.y) < 1e-12 && fabs(r.z - p.about.z) < 1e-12);
        }
    }
}

/* axle_pose keeps the set-up of the last axle it saw: a changed hardpoint (even the
 * smallest) is seen at once, an axle that fails to set up is not kept, and going
 * back to an axle gives its poses bit for bit, whatever came between. */
static void test_setup_kept(void **state)
{
    (void)state;
    struct axle_params a, b, bad;
    layout_axle(SUSP_DOUBLE_WISHBONE, &a);
    b = a;
    b.lower_inner.z = nextafter(b.lower_inner.z, 1); /* one ulp higher */
    struct axle_pose pa = pose_at(&a, 4 * DEG, AXLE_ABOUT_M, 0);
    struct axle_pose pb = pose_at(&b, 4 * DEG, AXLE_ABOUT_M, 0);
    assert_true(memcmp(&pa.wheel[0].lower_inner, &pb.wheel[0].lower_inner,
                       sizeof pa.wheel[0].lower_inner) != 0);
    bad = a;
    bad.lower_inner = bad.lower_outer; /* no lower arm */
    struct axle_pose_in in = {.phi = 4 * DEG};
    struct axle_pose p;
    assert_int_equal(axle_pose(&bad, &in, &p), RB_ENOSOLUTION);
    assert_int_equal(axle_pose(&bad, &in, &p), RB_ENOSOLUTION); /* again: still refused */
    for (int l = 0; l < SUSP_LAYOUT_COUNT; l++) {
        struct axle_params o;
        layout_axle(l, &o);
        pose_at(&o, -3 * DEG, AXLE_ABOUT_T, 0.01);
    }
    struct axle_pose again = pose_at(&a, 4 * DEG, AXLE_ABOUT_M, 0);
    assert_memory_equal(&again.wheel, &pa.wheel, sizeof pa.wheel);
    assert_memory_equal(&again.q_centre, &pa.q_centre, sizeof pa.q_centre);
    assert_memory_equal(&again.body_outline, &pa.body_outline, sizeof pa.body_outline);
}

static void test_errors(void **state)
{
    (void)state;
    struct axle_params a;
    struct axle_pose p;
    struct axle_first_order fo;
    layout_axle(SUSP_MACPHERSON, &a);
    struct axle_pose_in in = {.phi = NAN};
    assert_int_equal(axle_pose(&a, &in, &p), RB_EINVAL);
    in.phi = 80 * DEG;
    enum rb_status st = axle_pose(&a, &in, &p);
    assert_true(st == RB_ERANGE || st == RB_ENOSOLUTION);
    in.phi = 0;
    in.heave = 2.0; /* lift the body 2 m: the wheels cannot stay on the road */
    st = axle_pose(&a, &in, &p);
    assert_true(st == RB_ERANGE || st == RB_ENOSOLUTION);
    /* a zero-length lower arm */
    a.lower_inner = a.lower_outer;
    assert_int_equal(axle_first_order(&a, &fo), RB_ENOSOLUTION);
    /* a swing arm pivot right above the contact: the wheel cannot move vertically */
    layout_axle(SUSP_SWING_ARM, &a);
    a.pivot = (struct point2){a.t / 2, 0.3};
    assert_int_equal(axle_first_order(&a, &fo), RB_ENOSOLUTION);
    layout_axle(SUSP_SWING_ARM, &a);
    a.t = -1;
    assert_int_equal(axle_first_order(&a, &fo), RB_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reference_pose),
        cmocka_unit_test(test_first_order_closed_form),
        cmocka_unit_test(test_camber_gain_fd),
        cmocka_unit_test(test_body_ic_is_q),
        cmocka_unit_test(test_patch_shift_t_b),
        cmocka_unit_test(test_jacking_centre),
        cmocka_unit_test(test_limit_swing_on_centre_line),
        cmocka_unit_test(test_limit_parallel_wishbones),
        cmocka_unit_test(test_limit_c_outboard),
        cmocka_unit_test(test_patch_symmetry),
        cmocka_unit_test(test_pose_consistency),
        cmocka_unit_test(test_setup_kept),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
