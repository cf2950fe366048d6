/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
#include "vehicle.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "axle.h"
#include "linkage.h"

/* The layouts.  Default hardpoints are for a wheel whose reference contact point is at
 * y = t/2 and whose tyre radius is 0.30 m, stored as (y - t/2, z); y offsets and heights
 * scale with the tyre radius when another radius is asked for.  They give, at reference,
 * no-roll centres of a realistic height: swing arm ~0.36 m (a swing axle's high centre),
 * MacPherson ~0.06 m, double wishbone ~0.08 m. */
#define HP(f) offsetof(struct axle_params, f), offsetof(struct axle_wheel_pose, f)
#define ON_BODY(f, y, z)                                                                           \
    {                                                                                              \
#f, true, HP(f), 0,                                                                        \
        {                                                                                          \
            y, z                                                                                   \
        }                                                                                          \
    }
#define ON_CARRIER(f, y, z)                                                                        \
    {                                                                                              \
#f, false, HP(f), offsetof(struct linkage_state, f),                                       \
        {                                                                                          \
            y, z                                                                                   \
        }                                                                                          \
    }
#define W     VEHICLE_LAYOUT_CENTRE
#define BAR   VEHICLE_LINK_BAR
#define STRUT VEHICLE_LINK_STRUT
#define STUB  VEHICLE_LINK_STUB
#define BENT  VEHICLE_LINK_BENT

/* clang-format off */
static const struct vehicle_layout layouts[SUSP_LAYOUT_COUNT] = {
    [SUSP_SWING_ARM] = {
        .id = SUSP_SWING_ARM, .name = "swing-arm", .title = "swing arm",
        .short_title = "swing arm", .book_order = 1,
        .npoints = 1, .point = {ON_BODY(pivot, -0.66, 0.32)},
        .links = {1, {{0, W, BAR}}, 1, {0}},
        .links_sheet = {1, {{0, W, BAR}}, 1, {0}},
        .nic_lines = 0,
        .init = linkage_init_swing_arm, .place = linkage_place_swing_arm,
    },
    [SUSP_DOUBLE_WISHBONE] = {
        .id = SUSP_DOUBLE_WISHBONE, .name = "double-wishbone", .title = "double wishbone",
        .short_title = "wishbones", .book_order = 3,
        .npoints = 4,
        .point = {ON_BODY(lower_inner, -0.43, 0.16), ON_CARRIER(lower_outer, -0.05, 0.14),
                  ON_BODY(upper_inner, -0.31, 0.46), ON_CARRIER(upper_outer, -0.09, 0.48)},
        .links = {4, {{0, 1, BAR}, {2, 3, BAR}, {1, 3, BAR}, {1, W, STUB}}, 4, {0, 1, 2, 3}},
        .links_sheet = {3, {{0, 1, BAR}, {2, 3, BAR}, {1, 3, BENT}}, 4, {0, 2, 1, 3}},
        .nic_lines = 2, .ic_line = {{0, 1}, {2, 3}}, .ic_line_n = {2, 2},
        .init = linkage_init_double_wishbone, .place = linkage_place_double_wishbone,
    },
    [SUSP_MACPHERSON] = {
        .id = SUSP_MACPHERSON, .name = "macpherson", .title = "MacPherson strut",
        .short_title = "MacPherson", .book_order = 2,
        .npoints = 4,
        .point = {ON_BODY(lower_inner, -0.38, 0.18), ON_CARRIER(lower_outer, -0.04, 0.17),
                  ON_BODY(strut_top, -0.14, 0.72), ON_CARRIER(strut_lower, -0.08, 0.36)},
        .links = {4, {{0, 1, BAR}, {2, 3, STRUT}, {3, 1, BAR}, {3, W, STUB}}, 3, {0, 1, 2}},
        .links_sheet = {3, {{0, 1, BAR}, {1, 3, BENT}, {3, 2, STRUT}}, 3, {0, 1, 2}},
        .nic_lines = 2, .ic_line = {{0, 1}, {2, 0}}, .ic_line_n = {2, 1},
        .init = linkage_init_macpherson, .place = linkage_place_macpherson,
    },
};
/* clang-format on */

#undef HP
#undef ON_BODY
#undef ON_CARRIER
#undef W
#undef BAR
#undef STRUT
#undef STUB
#undef BENT

const struct vehicle_layout *vehicle_layout(enum susp_layout layout)
{
    return (unsigned)layout < SUSP_LAYOUT_COUNT ? &layouts[layout] : NULL;
}

const struct vehicle_layout *vehicle_layout_in_book_order(int k)
{
    for (int i = 0; i < SUSP_LAYOUT_COUNT; i++)
        if (layouts[i].book_order == k)
            return &layouts[i];
    return NULL;
}

enum susp_layout vehicle_layout_numbered(int k)
{
    const struct vehicle_layout *d = vehicle_layout_in_book_order(k);
    struct vehicle v;
    if (d)
        return d->id;
    vehicle_default(&v);
    return v.front.layout;
}

const char *vehicle_layout_title(enum susp_layout layout)
{
    const struct vehicle_layout *d = vehicle_layout(layout);
    return d ? d->title : "?";
}

const struct vehicle_hardpoint *vehicle_layout_point(enum susp_layout layout, size_t param)
{
    const struct vehicle_layout *d = vehicle_layout(layout);
    for (int i = 0; d && i < d->npoints; i++)
        if (d->point[i].param == param)
            return &d->point[i];
    return NULL;
}

struct point2 vehicle_hardpoint_of(const struct axle_params *a, const struct vehicle_hardpoint *h)
{
    return *(const struct point2 *)(const void *)((const char *)a + h->param);
}

/* A default hardpoint for this track and tyre, rounded to a picometre: 0.73 - 0.05
 * is 0.6799999999999999 in binary, and a teacher's `vehicle --dump` shows 0.68. */
static double to_pm(double v)
{
    return round(v * 1e12) / 1e12;
}

static struct point2 place(struct point2 rel, double half_track, double scale)
{
    return (struct point2){to_pm(half_track + scale * rel.y), to_pm(scale * rel.z)};
}

void vehicle_axle_as(const struct axle_params *own, enum susp_layout layout,
                     struct axle_params *out)
{
    if (own->layout == layout)
        *out = *own;
    else
        vehicle_default_axle(own, layout, out);
}

void vehicle_default_axle(const struct axle_params *base, enum susp_layout layout,
                          struct axle_params *out)
{
    struct axle_params a = *base;
    const struct vehicle_layout *d = vehicle_layout(layout);
    double half = a.t / 2, s = a.tyre_radius / 0.30;

    a.layout = layout;
    a.pivot = a.lower_inner = a.lower_outer = a.upper_inner = a.upper_outer = a.strut_top =
        a.strut_lower = (struct point2){0, 0};
    for (int i = 0; d && i < d->npoints; i++)
        *(struct point2 *)(void *)((char *)&a + d->point[i].param) =
            place(d->point[i].template, half, s);
    *out = a;
}

/* The built-in car: a compact front-engined five-door of the chapter's class
 * (about 1250 kg, 2.6 m wheelbase), MacPherson struts in front and a
 * double-wishbone rear.  Inertia and stiffness values are typical of published
 * data for such cars; the roll stiffness gives about 5 deg of roll per g and the
 * cornering stiffnesses a mildly understeering car. */
void vehicle_default(struct vehicle *out)
{
    struct axle_params front = {
        .t = 1.48,
        .tyre_radius = 0.30,
        .static_camber = -0.5 * M_PI / 180,
        .k_phi = 40000,
        .c_phi = 3000,
        .C = 110000,
        .C_gamma = 10000,
        .k = 50000,
        .c = 5000,
        .m_unsprung = 80,
    };
    struct axle_params rear = {
        .t = 1.46,
        .tyre_radius = 0.30,
        .static_camber = -1.0 * M_PI / 180,
        .k_phi = 28000,
        .c_phi = 2300,
        .C = 100000,
        .C_gamma = 10000,
        .k = 45000,
        .c = 4500,
        .m_unsprung = 70,
    };
    *out = (struct vehicle){
        .name = "built-in compact car (rollab default)",
        .m = 1250,
        .h = 0.55,
        .a1 = 1.05,
        .a2 = 1.55,
        .Jx = 450,
        .Jy = 1600,
        .Jz = 1750,
        .Jzx = 50,
    };
    vehicle_default_axle(&front, SUSP_MACPHERSON, &out->front);
    vehicle_default_axle(&rear, SUSP_DOUBLE_WISHBONE, &out->rear);
}

const char *vehicle_layout_name(enum susp_layout layout)
{
    const struct vehicle_layout *d = vehicle_layout(layout);
    return d ? d->name : NULL;
}

size_t vehicle_layout_list(char *buf, size_t size)
{
    size_t n = 0;
    if (size)
        buf[0] = 0;
    for (int i = 0; i < SUSP_LAYOUT_COUNT; i++) {
        int k = snprintf(buf + (n < size ? n : size), n < size ? size - n : 0, "%s%s",
                         i ? ", " : "", layouts[i].name);
        n += k > 0 ? (size_t)k : 0;
    }
    return n;
}

int vehicle_layout_from_name(const char *name)
{
    for (int i = 0; i < SUSP_LAYOUT_COUNT; i++)
        if (name && strcmp(name, layouts[i].name) == 0)
            return i;
    return -1;
}
