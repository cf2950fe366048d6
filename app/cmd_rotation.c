/* cmd_rotation.c - `rollab calc rotation` and `rollab calc rates`: the
 * orientation model of §9.2-9.4 as numbers (model/rotation.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "json.h"
#include "rotation.h"

static const char rotation_help[] =
    "Usage: rollab calc rotation --angles A1,A2,A3 [--sequence SEQ] [--radians] [--json]\n"
    "\n"
    "The passive rotation matrices of a three-axis sequence, eqs. (9.1)-(9.8):\n"
    "{v}_S3 = R {v}_S0 with R = R_a3(A3) R_a2(A2) R_a1(A1); the rows of R are the\n"
    "body axes i3, j3, k3 written in S0.\n"
    "\n"
    "Options:\n"
    "  -s, --sequence SEQ   axes of the three elemental rotations, 1 = i, 2 = j, 3 = k:\n"
    "                       321 (yaw psi, pitch theta, roll phi; the default), 313\n"
    "                       (classical Euler), or any of 123 132 213 231 312 121 131\n"
    "                       212 232 323\n"
    "  -a, --angles A1,A2,A3  the three angles in sequence order, degrees\n"
    "                       (for 321: psi, theta, phi; theta > 0 nose down,\n"
    "                       phi > 0 left side up)\n"
    "      --radians        angles are in radians\n"
    "      --json           JSON (SI: radians) instead of text\n"
    "  -h, --help           this help\n"
    "\n"
    "JSON keys:\n"
    "  \"sequence\"        the sequence, e.g. \"321\"\n"
    "  \"angles\"          [A1, A2, A3], rad\n"
    "  \"elemental\"       the three elemental matrices, in sequence order\n"
    "  \"R\"               3x3 body matrix, rows i3, j3, k3 in S0\n"
    "  \"frames\"          {\"S1\", \"S2\", \"S3\"}: matrices of S1, S2, S3 from S0\n"
    "  \"line_of_nodes\"   unit vector in S0 of the axis S1 and S2 share (eq. 9.2);\n"
    "                    null at gimbal lock\n"
    "  \"gimbal_lock\"     true when the first and last axes are parallel\n"
    "  \"body_axes_s1\"    321 only: i3, j3, k3 in S1, exact (9.13) and\n"
    "                    \"body_axes_s1_linear\" (9.14), with \"linear_error\"\n";

static const char rates_help[] =
    "Usage: rollab calc rates --angles A1,A2,A3 --rates R1,R2,R3 [--sequence SEQ]\n"
    "                         [--accels D1,D2,D3] [--radians] [--json]\n"
    "\n"
    "The body angular velocity Omega = p i3 + q j3 + r k3 (eq. 9.4) from the angles\n"
    "and their rates: exact for any sequence (eq. 9.5, 9.9), and for 321 the\n"
    "first-order forms (9.10) and, without pitch, (9.12).  With --accels, the\n"
    "angular acceleration components (eqs. 9.15, 9.16).\n"
    "\n"
    "Options:\n"
    "  -s, --sequence SEQ    as in 'rollab calc rotation' (default 321)\n"
    "  -a, --angles A1,A2,A3 the angles, degrees (321: psi, theta, phi)\n"
    "  -r, --rates R1,R2,R3  their time rates, deg/s (321: psi', theta', phi')\n"
    "      --accels D1,D2,D3 their second derivatives, deg/s^2 (optional)\n"
    "      --radians         angles in rad, rates in rad/s, accels in rad/s^2\n"
    "      --json            JSON (SI: rad/s) instead of text\n"
    "  -h, --help            this help\n"
    "\n"
    "JSON keys:\n"
    "  \"sequence\", \"angles\" (rad), \"rates\" (rad/s)\n"
    "  \"pqr\"            [p, q, r] exact, rad/s (eq. 9.9 for 321)\n"
    "  \"pqr_linear\"     321 only: first order in theta, phi (eq. 9.10)\n"
    "  \"pqr_no_pitch\"   321 only: no pitch (eq. 9.12)\n"
    "  \"error_linear\", \"error_no_pitch\"  321 only: |pqr_x - pqr|, rad/s\n"
    "  \"accels\", \"pqr_dot\" (exact), \"pqr_dot_linear\" (9.16, 321 only): with --accels\n"
    "The linear forms exist only for the vehicle sequence 321; for other sequences\n"
    "they are omitted and \"note\" says so.\n";

enum { OPT_RADIANS = 256, OPT_JSON, OPT_ACCELS };

struct rot_args {
    struct rot_sequence seq;
    char seq_name[4];
    double angles[3], rates[3], accels[3];
    bool have_angles, have_rates, have_accels, radians, json;
};

static const char *const greek_321[3] = {"ψ", "θ", "φ"};
static const char *const greek_gen[3] = {"α₁", "α₂", "α₃"};

static const char *const *angle_names(const struct rot_sequence *seq)
{
    char n[4];
    rot_sequence_name(seq, n);
    return (strcmp(n, "321") == 0 || strcmp(n, "313") == 0) ? greek_321 : greek_gen;
}

/* Reads the options both commands share; returns -1 to go on, else an exit status. */
static int parse(int argc, char **argv, const char *cmd, bool with_rates, struct rot_args *a)
{
    static const struct option longopts[] = {
        {"sequence", required_argument, NULL, 's'},
        {"angles", required_argument, NULL, 'a'},
        {"rates", required_argument, NULL, 'r'},
        {"accels", required_argument, NULL, OPT_ACCELS},
        {"radians", no_argument, NULL, OPT_RADIANS},
        {"json", no_argument, NULL, OPT_JSON},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    *a = (struct rot_args){.seq = ROT_SEQUENCE_321};
    int c;
    while ((c = cli_getopt(argc, argv, with_rates ? "s:a:r:h" : "s:a:h", longopts, cmd)) != -1) {
        switch (c) {
        case 's':
            if (rot_sequence_parse(optarg, &a->seq))
                return cli_error("%s: --sequence: '%s' is not a three-axis sequence (three "
                                 "digits 1-3, no two equal in a row, e.g. 321 or 313)",
                                 cmd, optarg);
            break;
        case 'a':
            if (cli_list("--angles", optarg, a->angles, 3))
                return EXIT_USAGE;
            a->have_angles = true;
            break;
        case 'r':
            if (cli_list("--rates", optarg, a->rates, 3))
                return EXIT_USAGE;
            a->have_rates = true;
            break;
        case OPT_ACCELS:
            if (!with_rates)
                return cli_error("%s: unknown option '--accels' (see 'rollab %s --help')", cmd,
                                 cmd);
            if (cli_list("--accels", optarg, a->accels, 3))
                return EXIT_USAGE;
            a->have_accels = true;
            break;
        case OPT_RADIANS: a->radians = true; break;
        case OPT_JSON: a->json = true; break;
        case 'h': return cli_help(with_rates ? rates_help : rotation_help);
        default: return EXIT_USAGE;
        }
    }
    if (cli_no_operands(argc, argv, cmd))
        return EXIT_USAGE;
    if (!a->have_angles)
        return cli_error("%s: --angles A1,A2,A3 is required (see 'rollab %s --help')", cmd, cmd);
    if (with_rates && !a->have_rates)
        return cli_error("%s: --rates R1,R2,R3 is required (see 'rollab %s --help')", cmd, cmd);
    if (!a->radians)
        for (int i = 0; i < 3; i++) {
            a->angles[i] = cli_deg2rad(a->angles[i]);
            a->rates[i] = cli_deg2rad(a->rates[i]);
            a->accels[i] = cli_deg2rad(a->accels[i]);
        }
    rot_sequence_name(&a->seq, a->seq_name);
    return -1;
}

static void json_matrix(struct json *j, const char *key, const struct mat3 *m)
{
    json_key(j, key);
    json_array(j);
    for (int r = 0; r < 3; r++)
        json_numbers(j, m->m[r], 3);
    json_end(j);
}

/* Width on screen of UTF-8 text: code points, counting combining marks as zero. */
static int utf8_width(const char *s)
{
    int w = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        if ((*p & 0xC0) != 0x80 && !(p[0] == 0xCC && p[1] >= 0x80)) /* U+0300.. combining */
            w++;
    return w;
}

/* Prints matrices side by side: a title over each, three rows each. */
static void print_matrices(const char *const *titles, const struct mat3 *m, int n)
{
    for (int k = 0; k < n; k++)
        printf("  %s%*s", titles[k], k + 1 < n ? 29 - utf8_width(titles[k]) : 0, "");
    printf("\n");
    for (int r = 0; r < 3; r++) {
        for (int k = 0; k < n; k++)
            printf("  [%8.4f %8.4f %8.4f ]", m[k].m[r][0] + 0.0, m[k].m[r][1] + 0.0,
                   m[k].m[r][2] + 0.0);
        printf("\n");
    }
}

static void print_angles(const struct rot_args *a)
{
    const char *const *g = angle_names(&a->seq);
    printf("Sequence %s:", a->seq_name);
    for (int i = 0; i < 3; i++)
        printf(" %s = %g°%s", g[i], cli_rad2deg(a->angles[i]), i < 2 ? "," : "");
    printf("\n");
}

int cmd_calc_rotation(int argc, char **argv)
{
    struct rot_args a;
    int st = parse(argc, argv, "calc rotation", false, &a);
    if (st >= 0)
        return st;

    struct rot_frames f;
    struct mat3 E[3];
    rot_frames(&a.seq, a.angles, &f);
    for (int k = 0; k < 3; k++)
        rot_elemental(a.seq.axis[k], a.angles[k], &E[k]);
    double nodes[3];
    bool gimbal = rot_line_of_nodes(&a.seq, a.angles, nodes) == RB_EGIMBAL;
    bool is321 = strcmp(a.seq_name, "321") == 0;

    if (a.json) {
        struct json j;
        json_init(&j, stdout);
        json_object(&j);
        json_kv_string(&j, "sequence", a.seq_name);
        json_kv_numbers(&j, "angles", a.angles, 3);
        json_key(&j, "elemental");
        json_array(&j);
        for (int k = 0; k < 3; k++) {
            json_object(&j);
            json_key(&j, "axis");
            json_int(&j, a.seq.axis[k]);
            json_matrix(&j, "matrix", &E[k]);
            json_end(&j);
        }
        json_end(&j);
        json_matrix(&j, "R", &f.R[3]);
        json_key(&j, "frames");
        json_object(&j);
        json_matrix(&j, "S1", &f.R[1]);
        json_matrix(&j, "S2", &f.R[2]);
        json_matrix(&j, "S3", &f.R[3]);
        json_end(&j);
        json_key(&j, "line_of_nodes");
        if (gimbal)
            json_null(&j);
        else
            json_numbers(&j, nodes, 3);
        json_key(&j, "gimbal_lock");
        json_bool(&j, gimbal);
        if (is321) {
            double ax[3][3], lin[3][3];
            rot_body_axes_in_s1(a.angles[1], a.angles[2], ax[0], ax[1], ax[2]);
            rot_body_axes_in_s1_linear(a.angles[1], a.angles[2], lin[0], lin[1], lin[2]);
            static const char *const names[3] = {"i3", "j3", "k3"};
            json_key(&j, "body_axes_s1");
            json_object(&j);
            for (int k = 0; k < 3; k++)
                json_kv_numbers(&j, names[k], ax[k], 3);
            json_end(&j);
            json_key(&j, "body_axes_s1_linear");
            json_object(&j);
            for (int k = 0; k < 3; k++)
                json_kv_numbers(&j, names[k], lin[k], 3);
            json_end(&j);
            json_kv_number(&j, "linear_error", rot_body_axes_linear_error(a.angles[1], a.angles[2]));
        }
        json_end(&j);
        return EXIT_DONE;
    }

    const char *const *g = angle_names(&a.seq);
    char titles[3][48];
    const char *tp[3];
    for (int k = 0; k < 3; k++) {
        snprintf(titles[k], sizeof titles[k], "R%d(%s)  (%s = %g°)", a.seq.axis[k], g[k], g[k],
                 cli_rad2deg(a.angles[k]));
        tp[k] = titles[k];
    }
    print_angles(&a);
    printf("\nElemental rotations, in order (passive, eqs. 9.6-9.8):\n");
    print_matrices(tp, E, 3);
    char t0[64], t1[64], t2[64];
    snprintf(t0, sizeof t0, "S1 = R%d(%s)", a.seq.axis[0], g[0]);
    snprintf(t1, sizeof t1, "S2 = R%d(%s) R%d(%s)", a.seq.axis[1], g[1], a.seq.axis[0], g[0]);
    snprintf(t2, sizeof t2, "R = S3 = R%d(%s) R%d(%s) R%d(%s)", a.seq.axis[2], g[2],
             a.seq.axis[1], g[1], a.seq.axis[0], g[0]);
    const char *ft[3] = {t0, t1, t2};
    printf("\nFrames from S0 ({v}_Sk = Sk {v}_S0); the rows of R are i3, j3, k3 in S0:\n");
    print_matrices(ft, &f.R[1], 3);
    if (gimbal)
        printf("\nGimbal lock: the first and last axes are parallel, the line of nodes is "
               "undefined\nand only a combination of the first and last angles is.\n");
    else
        printf("\nLine of nodes (the axis S1 and S2 share, eq. 9.2), in S0: "
               "[%.4f %.4f %.4f]\n", nodes[0] + 0.0, nodes[1] + 0.0, nodes[2] + 0.0);
    if (is321)
        printf("Linearised body axes (9.14) differ from the exact ones (9.13) by at most "
               "%.2g.\n", rot_body_axes_linear_error(a.angles[1], a.angles[2]));
    return EXIT_DONE;
}

static void print_pqr_row(const char *label, const double v[3], const double *exact)
{
    printf("  %-20s", label);
    for (int i = 0; i < 3; i++)
        printf(" %11.4f", cli_rad2deg(v[i]) + 0.0);
    if (exact) {
        double e = 0;
        for (int i = 0; i < 3; i++)
            e = fmax(e, fabs(v[i] - exact[i]));
        printf("   %9.4f", cli_rad2deg(e));
    }
    printf("\n");
}

static double max_diff(const double a[3], const double b[3])
{
    double e = 0;
    for (int i = 0; i < 3; i++)
        e = fmax(e, fabs(a[i] - b[i]));
    return e;
}

int cmd_calc_rates(int argc, char **argv)
{
    struct rot_args a;
    int st = parse(argc, argv, "calc rates", true, &a);
    if (st >= 0)
        return st;
    bool is321 = strcmp(a.seq_name, "321") == 0;
    double pqr[3], lin[3], nop[3], dot[3], dot_lin[3];
    rot_rates(&a.seq, a.angles, a.rates, pqr);
    rot_rates_linear(a.angles, a.rates, lin);
    rot_rates_no_pitch(a.angles, a.rates, nop);
    rot_accel(&a.seq, a.angles, a.rates, a.accels, dot);
    rot_accel_linear(a.angles, a.rates, a.accels, dot_lin);

    if (a.json) {
        struct json j;
        json_init(&j, stdout);
        json_object(&j);
        json_kv_string(&j, "sequence", a.seq_name);
        json_kv_numbers(&j, "angles", a.angles, 3);
        json_kv_numbers(&j, "rates", a.rates, 3);
        json_kv_numbers(&j, "pqr", pqr, 3);
        if (is321) {
            json_kv_numbers(&j, "pqr_linear", lin, 3);
            json_kv_numbers(&j, "pqr_no_pitch", nop, 3);
            json_kv_number(&j, "error_linear", max_diff(lin, pqr));
            json_kv_number(&j, "error_no_pitch", max_diff(nop, pqr));
        } else {
            json_kv_string(&j, "note", "the linear forms (9.10) and (9.12) are written for the "
                                       "vehicle sequence 321 only");
        }
        if (a.have_accels) {
            json_kv_numbers(&j, "accels", a.accels, 3);
            json_kv_numbers(&j, "pqr_dot", dot, 3);
            if (is321)
                json_kv_numbers(&j, "pqr_dot_linear", dot_lin, 3);
        }
        json_end(&j);
        return EXIT_DONE;
    }

    const char *const *g = angle_names(&a.seq);
    print_angles(&a);
    printf("Rates:");
    for (int i = 0; i < 3; i++)
        printf(" d%s/dt = %g°/s%s", g[i], cli_rad2deg(a.rates[i]), i < 2 ? "," : "");
    printf("\n\nAngular velocity in the body frame, Ω = p i3 + q j3 + r k3 (deg/s):\n");
    printf("  %-20s %11s %11s %11s%s\n", "", "p", "q", "r", is321 ? "   max error" : "");
    print_pqr_row(is321 ? "exact (9.9)" : "exact (9.5)", pqr, NULL);
    if (is321) {
        print_pqr_row("first order (9.10)", lin, pqr);
        print_pqr_row("no pitch (9.12)", nop, pqr);
    } else {
        printf("\nThe first-order forms (9.10) and (9.12) are written for the vehicle sequence\n"
               "321 only, so they are not shown for %s.\n", a.seq_name);
    }
    if (a.have_accels) {
        printf("\nAngular acceleration components (deg/s^2), eq. (9.15):\n");
        printf("  %-20s %11s %11s %11s%s\n", "", "p'", "q'", "r'", is321 ? "   max error" : "");
        print_pqr_row("exact", dot, NULL);
        if (is321)
            print_pqr_row("first order (9.16)", dot_lin, dot);
    }
    return EXIT_DONE;
}
