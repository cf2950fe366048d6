/* exercise_scene.c - Fig. 9.10 and the practice drawings of exercise 9.9.1
 * (figures/exercise_scene.h): reference and rolled poses from model/axle.h, the
 * construction of C and Q, and q and b dimensioned. */
#include "exercise_scene.h"

#include <math.h>
#include <stdio.h>

#include "axle.h"

#define DEG (M_PI / 180)

#define PAGE_W 180.0     /* mm */
#define MARGIN 8.0       /* mm, left and right of each panel's drawing */
#define TITLE_H 9.0      /* mm, the panel's title line */
#define GAP 5.0          /* mm between panels */
#define MAX_PANEL_H 95.0 /* mm of drawing per panel at most */
#define TYRE_W 0.20      /* m, section width of the drawn tyre */

/* Body frame (y, z) in metres to page millimetres: one panel's transform. */
struct xf {
    double s;      /* mm per metre */
    double x0, y0; /* page position of the body origin */
};

static struct vec2 pg(const struct xf *f, struct point2 p)
{
    return (struct vec2){f->x0 + f->s * p.y, f->y0 + f->s * p.z};
}

static struct point2 p2(double y, double z)
{
    return (struct point2){y, z};
}

struct bbox {
    double ymin, ymax, zmin, zmax;
};

static void grow(struct bbox *b, struct point2 p)
{
    b->ymin = fmin(b->ymin, p.y);
    b->ymax = fmax(b->ymax, p.y);
    b->zmin = fmin(b->zmin, p.z);
    b->zmax = fmax(b->zmax, p.z);
}

/* The hardpoints a layout uses, moved by a pose, for one wheel. */
static int wheel_points(enum susp_layout l, const struct axle_wheel_pose *w, struct point2 *out)
{
    int n = 0;
    if (l == SUSP_SWING_ARM) {
        out[n++] = w->pivot;
    } else {
        out[n++] = w->lower_inner;
        out[n++] = w->lower_outer;
        if (l == SUSP_DOUBLE_WISHBONE) {
            out[n++] = w->upper_inner;
            out[n++] = w->upper_outer;
        } else {
            out[n++] = w->strut_top;
            out[n++] = w->strut_lower;
        }
    }
    out[n++] = w->centre;
    out[n++] = w->contact;
    out[n++] = w->tyre_top;
    return n;
}

/* The segment through collinear points that covers them all. */
static void span_line(struct scene *sc, const struct xf *f, const struct point2 *p, int n,
                      enum scene_style st, enum scene_role role)
{
    double dy = p[n - 1].y - p[0].y, dz = p[n - 1].z - p[0].z;
    for (int i = 1; i < n && fabs(dy) + fabs(dz) < 1e-12; i++) {
        dy = p[i].y - p[0].y;
        dz = p[i].z - p[0].z;
    }
    int lo = 0, hi = 0;
    double tlo = 0, thi = 0;
    for (int i = 0; i < n; i++) {
        double t = (p[i].y - p[0].y) * dy + (p[i].z - p[0].z) * dz;
        if (t < tlo)
            tlo = t, lo = i;
        if (t > thi)
            thi = t, hi = i;
    }
    scene_line(sc, st, role, pg(f, p[lo]), pg(f, p[hi]));
}

static void tyre(struct scene *sc, const struct xf *f, const struct axle_wheel_pose *w,
                 enum scene_style st, enum scene_role role)
{
    double uy = w->tyre_top.y - w->contact.y, uz = w->tyre_top.z - w->contact.z;
    double len = hypot(uy, uz);
    double ny = uz / len * TYRE_W / 2, nz = -uy / len * TYRE_W / 2;
    /* corners chamfered a little, as a tyre's section is rounded */
    double c = 0.12;
    struct point2 bl = p2(w->contact.y - ny, w->contact.z - nz);
    struct point2 br = p2(w->contact.y + ny, w->contact.z + nz);
    struct point2 tl = p2(w->tyre_top.y - ny, w->tyre_top.z - nz);
    struct point2 tr = p2(w->tyre_top.y + ny, w->tyre_top.z + nz);
    struct point2 q[8] = {
        p2(bl.y + (br.y - bl.y) * c, bl.z + (br.z - bl.z) * c),
        p2(br.y + (bl.y - br.y) * c, br.z + (bl.z - br.z) * c),
        p2(br.y + (tr.y - br.y) * c * 0.3, br.z + (tr.z - br.z) * c * 0.3),
        p2(tr.y + (br.y - tr.y) * c * 0.3, tr.z + (br.z - tr.z) * c * 0.3),
        p2(tr.y + (tl.y - tr.y) * c, tr.z + (tl.z - tr.z) * c),
        p2(tl.y + (tr.y - tl.y) * c, tl.z + (tr.z - tl.z) * c),
        p2(tl.y + (bl.y - tl.y) * c * 0.3, tl.z + (bl.z - tl.z) * c * 0.3),
        p2(bl.y + (tl.y - bl.y) * c * 0.3, bl.z + (tl.z - bl.z) * c * 0.3),
    };
    struct vec2 v[8];
    for (int i = 0; i < 8; i++)
        v[i] = pg(f, q[i]);
    scene_polygon(sc, st, role, v, 8, false);
}

static void joint(struct scene *sc, const struct xf *f, struct point2 p)
{
    scene_circle(sc, SCENE_THIN, ROLE_LINK, pg(f, p), 0.7, false);
}

/* One pose of the axle: body, links and tyres.  The reference pose is thin and
 * dashed, the rolled one thick. */
static void draw_pose(struct scene *sc, const struct xf *f, const struct axle_params *a,
                      const struct axle_pose *p, bool rolled)
{
    enum scene_style ls = rolled ? SCENE_THICK : SCENE_THIN;
    enum scene_style ws = rolled ? SCENE_THICK : SCENE_HIDDEN;
    enum scene_role lr = rolled ? ROLE_LINK : ROLE_REFERENCE;
    struct vec2 body[AXLE_BODY_OUTLINE_N];
    for (int i = 0; i < AXLE_BODY_OUTLINE_N; i++)
        body[i] = pg(f, p->body_outline[i]);
    scene_polygon(sc, rolled ? SCENE_THICK : SCENE_HIDDEN, rolled ? ROLE_BODY : ROLE_REFERENCE,
                  body, AXLE_BODY_OUTLINE_N, false);

    for (int k = 0; k < 2; k++) {
        const struct axle_wheel_pose *w = &p->wheel[k];
        switch (a->layout) {
        case SUSP_SWING_ARM:
            scene_line(sc, ls, lr, pg(f, w->pivot), pg(f, w->centre));
            if (rolled)
                joint(sc, f, w->pivot);
            break;
        case SUSP_DOUBLE_WISHBONE: {
            scene_line(sc, ls, lr, pg(f, w->lower_inner), pg(f, w->lower_outer));
            scene_line(sc, ls, lr, pg(f, w->upper_inner), pg(f, w->upper_outer));
            struct vec2 up[3] = {pg(f, w->lower_outer), pg(f, w->centre), pg(f, w->upper_outer)};
            scene_polyline(sc, ls, lr, up, 3);
            if (rolled) {
                joint(sc, f, w->lower_inner);
                joint(sc, f, w->upper_inner);
                joint(sc, f, w->lower_outer);
                joint(sc, f, w->upper_outer);
            }
            break;
        }
        default: {
            scene_line(sc, ls, lr, pg(f, w->lower_inner), pg(f, w->lower_outer));
            struct vec2 up[3] = {pg(f, w->lower_outer), pg(f, w->centre), pg(f, w->strut_lower)};
            scene_polyline(sc, ls, lr, up, 3);
            scene_line(sc, ls, lr, pg(f, w->strut_lower), pg(f, w->strut_top));
            if (rolled) {
                joint(sc, f, w->lower_inner);
                joint(sc, f, w->lower_outer);
                joint(sc, f, w->strut_top);
            }
            break;
        }
        }
        tyre(sc, f, w, ws, rolled ? ROLE_WHEEL : ROLE_REFERENCE);
        if (rolled) {
            /* what the protractor is laid against: the wheel plane and the road normal */
            double uy = (w->tyre_top.y - w->contact.y), uz = (w->tyre_top.z - w->contact.z);
            scene_line(sc, SCENE_CENTRE, ROLE_AXIS,
                       pg(f, p2(w->contact.y - 0.08 * uy, w->contact.z - 0.08 * uz)),
                       pg(f, p2(w->tyre_top.y + 0.25 * uy, w->tyre_top.z + 0.25 * uz)));
            double hgt = 1.25 * hypot(uy, uz);
            scene_line(sc, SCENE_THIN, ROLE_AXIS, pg(f, w->contact),
                       pg(f, p2(w->contact.y, w->contact.z + hgt)));
        }
    }
}

/* The construction of C and Q for the left wheel at reference, and the heights. */
static void draw_construction(struct scene *sc, const struct xf *f, const struct axle_params *a,
                              const struct axle_pose *ref, const struct exercise_solution *s,
                              bool with_values)
{
    const struct axle_wheel_pose *w = &ref->wheel[0];
    struct point2 C = s->C, Q = p2(0, s->q), P = p2(a->t / 2, 0);
    char buf[96];

    if (!s->C_at_infinity) {
        if (a->layout != SUSP_SWING_ARM) {
            struct point2 lower[3] = {w->lower_inner, w->lower_outer, C};
            span_line(sc, f, lower, 3, SCENE_THIN, ROLE_DEFAULT);
        }
        if (a->layout == SUSP_DOUBLE_WISHBONE) {
            struct point2 upper[3] = {w->upper_inner, w->upper_outer, C};
            span_line(sc, f, upper, 3, SCENE_THIN, ROLE_DEFAULT);
        } else if (a->layout == SUSP_MACPHERSON) {
            struct point2 perp[2] = {w->strut_top, C};
            span_line(sc, f, perp, 2, SCENE_THIN, ROLE_DEFAULT);
        }
        struct point2 pcq[3] = {P, C, Q};
        span_line(sc, f, pcq, 3, SCENE_THIN, ROLE_DEFAULT);
        scene_point(sc, ROLE_POINT, pg(f, C), "<i>C</i>", SCENE_ANCHOR_NE);
        if (with_values)
            snprintf(buf, sizeof buf, "<i>b</i> = %.3f m", s->b);
        else
            snprintf(buf, sizeof buf, "<i>b</i>");
        scene_dimension(sc, pg(f, p2(C.y, 0)), pg(f, C), 0, buf);
    }
    scene_point(sc, ROLE_POINT, pg(f, P), "<i>P</i>", SCENE_ANCHOR_SE);
    scene_point(sc, ROLE_POINT, pg(f, Q), "<i>Q</i>", SCENE_ANCHOR_E);
    if (with_values)
        snprintf(buf, sizeof buf, "<i>q</i> = %.3f m", s->q);
    else
        snprintf(buf, sizeof buf, "<i>q</i>");
    if (fabs(s->q) > 1e-4)
        scene_dimension(sc, pg(f, p2(0, 0)), pg(f, Q), s->q > 0 ? 7 : -7, buf);
}

/* Scales a drawing office would use, as 1:n. */
static double nice_scale(double max_mm_per_m)
{
    static const double n[] = {5, 8, 10, 12.5, 15, 20, 25, 30, 40, 50, 60, 75, 100, 150, 200};
    for (size_t i = 0; i < sizeof n / sizeof n[0]; i++)
        if (1000 / n[i] <= max_mm_per_m)
            return 1000 / n[i];
    return max_mm_per_m;
}

struct panel {
    struct axle_pose ref, rolled;
    struct exercise_solution sol;
    struct bbox box;
    double s, height; /* mm per m; panel height, mm (title included) */
};

static enum rb_status plan_panel(const struct axle_params *a, double phi, struct panel *pn)
{
    struct axle_pose_in in0 = {.phi = 0, .about = AXLE_ABOUT_M};
    struct axle_pose_in in1 = {.phi = phi, .about = AXLE_ABOUT_M};
    enum rb_status st;
    if ((st = exercise_solve(a, phi, &pn->sol)) || (st = axle_pose(a, &in0, &pn->ref)) ||
        (st = axle_pose(a, &in1, &pn->rolled)))
        return st;
    struct bbox b = {0, 0, 0, 0};
    const struct axle_pose *poses[2] = {&pn->ref, &pn->rolled};
    for (int i = 0; i < 2; i++) {
        for (int k = 0; k < 2; k++) {
            struct point2 pts[8];
            int n = wheel_points(a->layout, &poses[i]->wheel[k], pts);
            for (int j = 0; j < n; j++)
                grow(&b, pts[j]);
        }
        for (int j = 0; j < AXLE_BODY_OUTLINE_N; j++)
            grow(&b, poses[i]->body_outline[j]);
    }
    if (!pn->sol.C_at_infinity)
        grow(&b, pn->sol.C);
    grow(&b, p2(0, pn->sol.q));
    b.ymin -= TYRE_W;
    b.ymax += TYRE_W;
    b.zmin -= 0.06;
    b.zmax += 0.12;
    pn->box = b;
    double sx = (PAGE_W - 2 * MARGIN) / (b.ymax - b.ymin);
    double sz = MAX_PANEL_H / (b.zmax - b.zmin);
    pn->s = nice_scale(fmin(sx, sz));
    pn->height = TITLE_H + pn->s * (b.zmax - b.zmin) + 4;
    return RB_OK;
}

static const char *layout_title(enum susp_layout l)
{
    return l == SUSP_SWING_ARM ? "swing arm"
           : l == SUSP_DOUBLE_WISHBONE ? "double wishbone" : "MacPherson strut";
}

static void draw_panel(struct scene *sc, int i, const struct axle_params *a, double phi,
                       const struct panel *pn, double top, bool with_values)
{
    const struct bbox *b = &pn->box;
    double drawing_w = pn->s * (b->ymax - b->ymin);
    struct xf f = {.s = pn->s,
                   .x0 = (PAGE_W - drawing_w) / 2 - pn->s * b->ymin,
                   .y0 = top - TITLE_H - pn->s * b->zmax};
    char buf[160];

    snprintf(buf, sizeof buf, "<b>%d</b>   %s,  <i>φ</i> = %.0f°,  scale 1:%g", i + 1,
             layout_title(a->layout), phi / DEG, 1000 / pn->s);
    scene_text(sc, ROLE_TEXT, (struct vec2){MARGIN, top - 2}, buf, SCENE_ANCHOR_SE);

    /* the road, fixed; the body rolls above it */
    scene_road(sc, pg(&f, p2(b->ymin, 0)), pg(&f, p2(b->ymax, 0)), 2.5);
    /* centre lines: the body's at reference and rolled, meeting at M */
    double zc0 = fmin(b->zmin + 0.03, pn->sol.q - 0.05), zc1 = b->zmax - 0.04;
    scene_line(sc, SCENE_CENTRE, ROLE_REFERENCE, pg(&f, p2(0, zc0)), pg(&f, p2(0, zc1)));
    scene_line(sc, SCENE_CENTRE, ROLE_AXIS,
               pg(&f, axle_body_to_road(&pn->rolled, p2(0, pn->sol.q))),
               pg(&f, axle_body_to_road(&pn->rolled, p2(0, zc1))));
    double arm = fmin(0.35, 0.8 * (zc1 - pn->sol.q));
    if (fabs(phi) > 1e-6 && arm > 0.05)
        scene_angle(sc, ROLE_DIMENSION, pg(&f, pn->rolled.about), pn->s * arm, M_PI / 2,
                    M_PI / 2 + phi, "<i>φ</i>");

    draw_pose(sc, &f, a, &pn->ref, false);
    draw_construction(sc, &f, a, &pn->ref, &pn->sol, with_values);
    draw_pose(sc, &f, a, &pn->rolled, true);
}

enum rb_status exercise_scene_build(const struct exercise_set *set, double phi,
                                    bool with_values, struct scene *out)
{
    struct panel pn[EXERCISE_CASES];
    double total = 4;
    enum rb_status st;

    if (!set || !out || !isfinite(phi))
        return RB_EINVAL;
    for (int i = 0; i < EXERCISE_CASES; i++) {
        if ((st = plan_panel(&set->axle[i], phi, &pn[i])))
            return st;
        total += pn[i].height + (i ? GAP : 0);
    }
    out->width_mm = PAGE_W;
    out->height_mm = total + 2;
    double top = out->height_mm - 3;
    for (int i = 0; i < EXERCISE_CASES; i++) {
        draw_panel(out, i, &set->axle[i], phi, &pn[i], top, with_values);
        top -= pn[i].height + GAP;
    }
    return scene_ok(out) ? RB_OK : RB_ENOMEM;
}

/* --- the registered scenes ------------------------------------------------ */

static const char *const values_choices[] = {"no", "yes", NULL};

static const struct fig_param_spec p_9_10[] = {
    {"phi", FIGP_NUMBER, EXERCISE_PHI_DEG, -10, 10, 1, "deg", NULL, "roll angle"},
    {"values", FIGP_CHOICE, 0, 0, 1, 1, "", values_choices,
     "write the values of q and b beside their symbols"},
};

static enum rb_status build_9_10(const struct vehicle *veh, const double *v, struct scene *out)
{
    struct exercise_set set;
    (void)veh; /* the exercise's axles are its own, not the vehicle's */
    exercise_book(&set);
    return exercise_scene_build(&set, v[0] * DEG, v[1] > 0.5, out);
}

const struct fig_def fig_def_9_10 = {
    .id = "9.10",
    .title = "Roll motion and camber variation: the three cases of exercise 9.9.1",
    .caption = "Front view of three axles (MacPherson strut, swing arm, double wishbone) rolled "
               "about their track invariant points; the construction of the instantaneous "
               "centre C and the no-roll centre Q, with the heights q and b, for checking "
               "eq. (9.52) with a ruler and a protractor.",
    .book_figure = "Fig. 9.10",
    .batch = true,
    .params = p_9_10,
    .nparams = sizeof p_9_10 / sizeof p_9_10[0],
    .build = build_9_10,
};

static const struct fig_param_spec p_practice[] = {
    {"seed", FIGP_NUMBER, 1, 0, EXERCISE_SEED_MAX, 1, "", NULL,
     "practice seed (the same seed as 'rollab check 9.9.1 --seed N')"},
    {"phi", FIGP_NUMBER, EXERCISE_PHI_DEG, -10, 10, 1, "deg", NULL, "roll angle"},
    {"values", FIGP_CHOICE, 0, 0, 1, 1, "", values_choices,
     "write the values of q and b beside their symbols"},
};

static enum rb_status build_practice(const struct vehicle *veh, const double *v,
                                     struct scene *out)
{
    struct exercise_set set;
    enum rb_status st;
    (void)veh;
    if (!(v[0] >= 0 && v[0] <= EXERCISE_SEED_MAX) || v[0] != floor(v[0]))
        return RB_ERANGE;
    if ((st = exercise_generate((uint32_t)v[0], &set)))
        return st;
    return exercise_scene_build(&set, v[1] * DEG, v[2] > 0.5, out);
}

const struct fig_def fig_def_exercise_practice = {
    .id = "exercise-practice",
    .title = "Exercise 9.9.1: practice cases",
    .caption = "Three new axles made from a seed, drawn like Fig. 9.10 for measuring q, b and "
               "the camber change under roll.",
    .book_figure = NULL,
    .batch = false,
    .params = p_practice,
    .nparams = sizeof p_practice / sizeof p_practice[0],
    .build = build_practice,
};
