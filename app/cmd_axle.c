/* cmd_axle.c - `rollab calc axle`: one axle's roll kinematics (model/axle.h,
 * Section 9.5.1, Figs 9.4-9.7, eq. 9.52): the exact pose of both wheels for a
 * roll about M, T, B or a height, with heave, and the first-order quantities. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "axle.h"
#include "cli.h"
#include "commands.h"
#include "json.h"
#include "vehicle_opt.h"

static const char axle_help[] =
    "Usage: rollab calc axle --roll DEG [--vehicle FILE] [--axle front|rear]\n"
    "                        [--suspension LAYOUT] [--about M|T|B|HEIGHT]\n"
    "                        [--heave METRES] [--json]\n"
    "\n"
    "Rolls the body of one axle by DEG about a body point and solves both wheels'\n"
    "linkages so the rigid tyres touch the road (Section 9.5.1).  Front view,\n"
    "y left, z up, origin on the road under the centre line; roll > 0 lifts the\n"
    "left side.  Camber per wheel is top outward positive.  Also prints the\n"
    "first-order quantities at rest: the instantaneous centre C of the left wheel,\n"
    "its lateral distance L from the contact (positive inboard) and height b, the\n"
    "no-roll centre height q = b (t/2)/L, and the camber gain 1 - q/b (eq. 9.52).\n"
    "\n"
    "Options:\n"
    "  -r, --roll DEG         body roll, degrees (required)\n"
    "  -a, --axle front|rear  which axle (default front)\n"
    "  -s, --suspension L     replace the axle's layout by rollab's default one of\n"
    "                         kind L: swing-arm, double-wishbone, macpherson\n"
    "  -A, --about P          the body point rolled about: M (the track invariant\n"
    "                         point, at q; default), T (0.35 m above M), B (0.30 m\n"
    "                         below M) or a height above the road in metres\n"
    "  -z, --heave METRES     lift the body after rolling it (jacking), metres\n"
    "  -v, --vehicle FILE     a parameter file (default: the built-in car)\n"
    "      --json             JSON (SI: radians, metres) instead of text\n"
    "  -h, --help             this help\n"
    "\n"
    "JSON keys (SI):\n"
    "  \"axle\", \"suspension\"     which axle and its layout\n"
    "  \"roll\", \"heave\"          as asked, rad and m\n"
    "  \"left\", \"right\"          per wheel: \"contact\" [y, z], \"centre\" [y, z],\n"
    "                           \"camber\" (to the road) and \"camber_body\", rad,\n"
    "                           \"travel\" (m, + = bump), \"ic\" [y, z] of the\n"
    "                           instantaneous centre (null at infinity; then\n"
    "                           \"ic_dir\" gives its direction)\n"
    "  \"track\"                  distance between the contacts, m\n"
    "  \"patch_mid_offset\"       mid-point of the contacts minus the y of the point\n"
    "                           rolled about, m (+ = left)\n"
    "  \"about\"                  [y, z] of the point rolled about, road frame\n"
    "  \"no_roll_centre\"         [y, z] of the migrated no-roll centre Q (null when\n"
    "                           the lines P-C are parallel)\n"
    "  \"q\", \"b\", \"L\"            first order at rest, m (b, L null when C is at\n"
    "                           infinity)\n"
    "  \"camber_gain\"            dgamma/dphi = 1 - q/b (eq. 9.52), rotation about +x\n"
    "  \"first_order\"            {\"camber_change\": camber_gain * roll, rad,\n"
    "                           \"patch_shift\": (z_R - q) roll, m}\n";

enum { OPT_JSON = 256 };

struct axle_args {
    const char *path;
    bool front, json, have_roll, have_layout;
    int layout;
    double roll, heave, height;
    enum axle_about about;
};

static int parse(int argc, char **argv, struct axle_args *a)
{
    static const struct option longopts[] = {
        {"roll", required_argument, NULL, 'r'},
        {"axle", required_argument, NULL, 'a'},
        {"suspension", required_argument, NULL, 's'},
        {"about", required_argument, NULL, 'A'},
        {"heave", required_argument, NULL, 'z'},
        {"vehicle", required_argument, NULL, 'v'},
        {"json", no_argument, NULL, OPT_JSON},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    *a = (struct axle_args){.front = true, .about = AXLE_ABOUT_M};
    int c;
    while ((c = cli_getopt(argc, argv, "r:a:s:A:z:v:h", longopts, "calc axle")) != -1) {
        switch (c) {
        case 'r':
            if (cli_number("--roll", optarg, &a->roll))
                return EXIT_USAGE;
            a->have_roll = true;
            break;
        case 'a':
            if (strcmp(optarg, "front") == 0)
                a->front = true;
            else if (strcmp(optarg, "rear") == 0)
                a->front = false;
            else
                return cli_error("calc axle: --axle: '%s' is neither front nor rear", optarg);
            break;
        case 's':
            a->layout = vehicle_layout_from_name(optarg);
            if (a->layout < 0)
                return cli_error("calc axle: --suspension: '%s' is not one of swing-arm, "
                                 "double-wishbone, macpherson",
                                 optarg);
            a->have_layout = true;
            break;
        case 'A':
            if (strcmp(optarg, "M") == 0 || strcmp(optarg, "m") == 0)
                a->about = AXLE_ABOUT_M;
            else if (strcmp(optarg, "T") == 0 || strcmp(optarg, "t") == 0)
                a->about = AXLE_ABOUT_T;
            else if (strcmp(optarg, "B") == 0 || strcmp(optarg, "b") == 0)
                a->about = AXLE_ABOUT_B;
            else {
                if (cli_number("--about", optarg, &a->height))
                    return EXIT_USAGE;
                a->about = AXLE_ABOUT_HEIGHT;
            }
            break;
        case 'z':
            if (cli_number("--heave", optarg, &a->heave))
                return EXIT_USAGE;
            break;
        case 'v': a->path = optarg; break;
        case OPT_JSON: a->json = true; break;
        case 'h': return cli_help(axle_help);
        default: return EXIT_USAGE;
        }
    }
    if (cli_no_operands(argc, argv, "calc axle"))
        return EXIT_USAGE;
    if (!a->have_roll)
        return cli_error("calc axle: --roll DEG is required (see 'rollab calc axle --help')");
    if (fabs(a->roll) >= 90)
        return cli_error("calc axle: --roll: %g deg is not between -90 and 90", a->roll);
    return -1;
}

static const char *status_reason(enum rb_status st)
{
    switch (st) {
    case RB_ENOSOLUTION: return "a link cannot reach";
    case RB_ERANGE: return "the roll or heave is beyond the linkage's range";
    case RB_EDIVERGE: return "the linkage solver did not converge";
    default: return rb_strerror(st);
    }
}

static void json_pt(struct json *j, const char *key, struct point2 p)
{
    double v[2] = {p.y + 0.0, p.z + 0.0};
    json_kv_numbers(j, key, v, 2);
}

static void json_wheel(struct json *j, const char *key, const struct axle_wheel_pose *w)
{
    json_key(j, key);
    json_object(j);
    json_pt(j, "contact", w->contact);
    json_pt(j, "centre", w->centre);
    json_kv_number(j, "camber", w->camber);
    json_kv_number(j, "camber_body", w->camber_body);
    json_kv_number(j, "travel", w->travel);
    if (w->ic_at_infinity) {
        json_key(j, "ic");
        json_null(j);
        json_kv_numbers(j, "ic_dir", w->ic_dir, 2);
    } else {
        json_pt(j, "ic", w->ic);
    }
    json_end(j);
}

static void print_text(const struct axle_args *a, const struct axle_params *ax,
                       const struct axle_first_order *fo, const struct axle_pose *p)
{
    const struct axle_wheel_pose *L = &p->wheel[0], *R = &p->wheel[1];
    double q = fo->q;

    printf("%s axle, %s: roll %g° about %s (y %.3f m, z %.3f m), heave %.3f m\n\n",
           a->front ? "Front" : "Rear", vehicle_layout_name(ax->layout), a->roll,
           a->about == AXLE_ABOUT_HEIGHT ? "a point" : axle_about_name(a->about),
           p->about_body.y + 0.0, p->about_body.z + 0.0, p->heave);
    printf("  %-28s %12s %12s\n", "", "left", "right");
    printf("  %-28s %12.4f %12.4f\n", "contact y (m)", L->contact.y, R->contact.y);
    printf("  %-28s %12.4f %12.4f\n", "wheel centre z (m)", L->centre.z, R->centre.z);
    printf("  %-28s %12.3f %12.3f\n", "camber to road (°)", cli_rad2deg(L->camber),
           cli_rad2deg(R->camber));
    printf("  %-28s %12.3f %12.3f\n", "camber to body (°)", cli_rad2deg(L->camber_body),
           cli_rad2deg(R->camber_body));
    printf("  %-28s %12.1f %12.1f\n", "wheel travel (mm, + bump)", L->travel * 1e3,
           R->travel * 1e3);
    for (int k = 0; k < 2; k++) {
        const char *lab = k == 0 ? "instantaneous centre y (m)" : "instantaneous centre z (m)";
        char cell[2][24];
        for (int w = 0; w < 2; w++) {
            const struct axle_wheel_pose *wp = &p->wheel[w];
            if (wp->ic_at_infinity)
                snprintf(cell[w], sizeof cell[w], "%s", "infinite");
            else
                snprintf(cell[w], sizeof cell[w], "%.4f", k == 0 ? wp->ic.y : wp->ic.z);
        }
        printf("  %-28s %12s %12s\n", lab, cell[0], cell[1]);
    }
    printf("\n  %-28s %12.4f m  (at rest %.4f m)\n", "track", p->track, ax->t);
    printf("  %-28s %12.2f mm (first order (z_R - q) φ = %.2f mm)\n", "patch mid-point offset",
           p->patch_mid_offset * 1e3, (p->about_body.z - q) * p->phi * 1e3);
    if (p->q_at_infinity)
        printf("  %-28s %12s\n", "migrated no-roll centre Q", "at infinity");
    else
        printf("  %-28s %5.3f, %5.3f m\n", "migrated no-roll centre Q", p->q_centre.y,
               p->q_centre.z);
    printf("\nFirst order, at rest (left wheel; eq. 9.52)\n");
    if (fo->C_at_infinity)
        printf("  %-28s at infinity, direction (%.3f, %.3f)\n", "C", fo->C_dir[0], fo->C_dir[1]);
    else {
        printf("  %-28s %5.3f, %5.3f m\n", "C (y, z)", fo->C.y, fo->C.z);
        printf("  %-28s %12.4f m\n", "L (P to C, + inboard)", fo->L);
        printf("  %-28s %12.4f m\n", "b (height of C)", fo->b);
    }
    printf("  %-28s %12.4f m\n", "q (no-roll centre M)", q);
    double g = fo->camber_gain;
    printf("  %-28s %12.4f  (both wheels turn by %.3f° about +x;\n", "camber gain 1 - q/b", g,
           cli_rad2deg(g * p->phi));
    printf("  %-28s %12s   the wheels tilt %s the body, %.2f× the roll)\n", "", "",
           g > 0   ? "with"
           : g < 0 ? "against"
                   : "neither with nor against",
           fabs(g));
}

int cmd_calc_axle(int argc, char **argv)
{
    struct axle_args a;
    int st = parse(argc, argv, &a);
    if (st >= 0)
        return st;
    struct vehicle v;
    if ((st = vehicle_opt_load(a.path, &v)))
        return st;
    struct axle_params ax = a.front ? v.front : v.rear;
    if (a.have_layout)
        vehicle_default_axle(&ax, (enum susp_layout)a.layout, &ax);

    struct axle_first_order fo;
    enum rb_status rs = axle_first_order(&ax, &fo);
    if (rs)
        return cli_error("calc axle: the %s axle's linkage is impossible: %s",
                         a.front ? "front" : "rear", status_reason(rs));
    struct axle_pose_in in = {
        .phi = cli_deg2rad(a.roll), .about = a.about, .about_height = a.height, .heave = a.heave};
    struct axle_pose p;
    rs = axle_pose(&ax, &in, &p);
    if (rs)
        return cli_error("calc axle: no pose at %g° of roll and %g m of heave: %s", a.roll, a.heave,
                         status_reason(rs));

    if (!a.json) {
        print_text(&a, &ax, &fo, &p);
        return EXIT_DONE;
    }
    struct json j;
    json_init(&j, stdout);
    json_object(&j);
    json_kv_string(&j, "axle", a.front ? "front" : "rear");
    json_kv_string(&j, "suspension", vehicle_layout_name(ax.layout));
    json_kv_number(&j, "roll", p.phi);
    json_kv_number(&j, "heave", p.heave);
    json_wheel(&j, "left", &p.wheel[0]);
    json_wheel(&j, "right", &p.wheel[1]);
    json_kv_number(&j, "track", p.track);
    json_kv_number(&j, "patch_mid_offset", p.patch_mid_offset);
    json_pt(&j, "about", p.about);
    if (p.q_at_infinity) {
        json_key(&j, "no_roll_centre");
        json_null(&j);
    } else {
        json_pt(&j, "no_roll_centre", p.q_centre);
    }
    json_kv_number(&j, "q", fo.q);
    json_kv_number(&j, "b", fo.b);
    json_kv_number(&j, "L", fo.L);
    json_kv_number(&j, "camber_gain", fo.camber_gain);
    json_key(&j, "first_order");
    json_object(&j);
    json_kv_number(&j, "camber_change", fo.camber_gain * p.phi);
    json_kv_number(&j, "patch_shift", (p.about_body.z - fo.q) * p.phi);
    json_end(&j);
    json_end(&j);
    return EXIT_DONE;
}
