/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* test_cli_vehicle.c - `rollab vehicle` and `rollab calc vehicle` through the real
 * binary: the bad parameter file table (each case: its line, its reason, exit 2, one
 * line on stderr, nothing on stdout), dump -> load -> dump, --help, text and JSON. */
#include <math.h>
#include <stdbool.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "assert_near.h"
#include "harness.h"

#define G 9.80665

/* A valid file written out here, one key per line, so the table can name lines. */
static const char *const good[] = {
    "[vehicle]",                    /* 1 */
    "m = 1250",                     /* 2 */
    "h = 0.55",                     /* 3 */
    "a1 = 1.05",                    /* 4 */
    "a2 = 1.55",                    /* 5 */
    "Jx = 450",                     /* 6 */
    "Jy = 1600",                    /* 7 */
    "Jz = 1750",                    /* 8 */
    "[front]",                      /* 9 */
    "suspension = macpherson",      /* 10 */
    "t = 1.48",                     /* 11 */
    "tyre_radius = 0.3",            /* 12 */
    "lower_inner = 0.36, 0.18",     /* 13 */
    "lower_outer = 0.70, 0.17",     /* 14 */
    "strut_top = 0.60, 0.72",       /* 15 */
    "strut_lower = 0.66, 0.36",     /* 16 */
    "k_phi = 40000",                /* 17 */
    "C = 110000",                   /* 18 */
    "k = 50000",                    /* 19 */
    "[rear]",                       /* 20 */
    "suspension = double-wishbone", /* 21 */
    "t = 1.46",                     /* 22 */
    "tyre_radius = 0.3",            /* 23 */
    "lower_inner = 0.30, 0.16",     /* 24 */
    "lower_outer = 0.68, 0.14",     /* 25 */
    "upper_inner = 0.42, 0.46",     /* 26 */
    "upper_outer = 0.64, 0.48",     /* 27 */
    "k_phi = 28000",                /* 28 */
    "C = 100000",                   /* 29 */
    "k = 45000",                    /* 30 */
};
#define NGOOD (sizeof good / sizeof good[0])

/* One case: replace line `line` (1-based) by `text` (NULL deletes it), or with
 * insert set, put `text` before that line (line NGOOD + 1 appends). */
struct bad_case {
    int line;
    bool insert;
    const char *text;
    int want_line;
    const char *want; /* a piece of the reason */
};

static const struct bad_case cases[] = {
    {9, true, "Jzz = 50", 9, "unknown key 'Jzz' in [vehicle]"},
    {9, true, "jx = 50", 9, "did you mean 'Jx'"},
    {31, true, "[middle]\nwidth = 2", 32, "unknown section [middle]"},
    {1, true, "m = 1250", 1, "outside any section"},
    {7, false, NULL, 1, "missing required key 'Jy' in [vehicle]"},
    {19, false, NULL, 9, "missing required key 'k' in [front]"},
    {16, false, NULL, 9, "missing required key 'strut_lower' in [front]"},
    {6, true, "m = 1300", 6, "duplicate key 'm' in [vehicle] (first at line 2)"},
    {2, false, "m = heavy", 2, "'heavy' is not a number"},
    {2, false, "m = 1250 kg", 2, "is not a number"},
    {3, false, "h = nan", 3, "'nan' is not a finite number"},
    {4, false, "a1 = inf", 4, "'inf' is not a finite number"},
    {5, false, "a2 = 1e400", 5, "not a finite number"},
    {2, false, "m = 0", 2, "total mass must be greater than 0"},
    {2, false, "m = -1250", 2, "total mass must be greater than 0"},
    {6, false, "Jx = 0", 6, "must be greater than 0"},
    {11, false, "t = -1.48", 11, "track must be greater than 0"},
    {12, false, "tyre_radius = 0", 12, "rigid tyre radius must be greater than 0"},
    {17, false, "k_phi = -5", 17, "roll stiffness must be greater than 0"},
    {18, false, "C = 0", 18, "cornering stiffness must be greater than 0"},
    {19, true, "c_phi = -1", 19, "roll damping must be 0 or more"},
    {13, false, "lower_inner = 0.36", 13, "expected two numbers 'y, z'"},
    {13, false, "lower_inner = 0.36, x", 13, "the z value"},
    {19, true, "pivot = 0.1, 0.3", 19, "not a hardpoint of a macpherson suspension"},
    {10, false, "suspension = leaf-spring", 10, "'leaf-spring' is not one of"},
    {14, false, "lower_outer = 0.36, 0.18", 10, "impossible linkage"},
    {27, false, "upper_outer = 0.42, 0.46", 21, "impossible linkage"},
    /* an upper arm almost in line with the carrier: it cannot follow 5 degrees of roll */
    {26, false, "upper_inner = 0.603, 0.775", 21, "cannot follow"},
    /* a bus body on a car's springs; reported at the line of h */
    {2, false, "m = 15000", 3, "statically unstable in roll"},
    {8, true, "this line is no ini", 8, "syntax error"},
    {20, false, "[rear", 20, "syntax error"},
};

static char *file_text(const struct bad_case *c)
{
    size_t cap = 4096, len = 0;
    char *s = malloc(cap);
    assert_non_null(s);
    s[0] = 0;
    for (size_t i = 1; i <= NGOOD + 1; i++) {
        const char *line = i <= NGOOD ? good[i - 1] : NULL;
        if (c && (int)i == c->line) {
            if (c->insert) {
                len += (size_t)snprintf(s + len, cap - len, "%s\n", c->text);
            } else {
                line = c->text;
                if (!line)
                    continue;
            }
        }
        if (line)
            len += (size_t)snprintf(s + len, cap - len, "%s\n", line);
    }
    return s;
}

static void test_good_file(void **state)
{
    (void)state;
    char *dir = make_temp_dir(), path[512];
    snprintf(path, sizeof path, "%s/car.ini", dir);
    char *text = file_text(NULL);
    assert_int_equal(write_file(path, text), 0);
    struct run_result r;
    run_rollabv(&r, "calc", "vehicle", "--vehicle", path, "--json", NULL);
    assert_int_equal(r.status, 0);
    assert_string_equal(r.err, "");
    assert_non_null(strstr(r.out, "\"m\": 1250"));
    run_free(&r);
    free(text);
    rm_rf(dir);
    free(dir);
}

static void test_bad_files(void **state)
{
    (void)state;
    char *dir = make_temp_dir(), path[512], want[700];
    snprintf(path, sizeof path, "%s/car.ini", dir);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char *text = file_text(&cases[i]);
        assert_int_equal(write_file(path, text), 0);
        struct run_result r;
        run_rollabv(&r, "calc", "vehicle", "--vehicle", path, NULL);
        snprintf(want, sizeof want, "rollab: %s:%d: ", path, cases[i].want_line);
        if (r.status != 2 || strncmp(r.err, want, strlen(want)) != 0 ||
            !strstr(r.err, cases[i].want) || count_lines(r.err) != 1 || r.out_len != 0)
            fail_msg("case %zu (%s): status %d, stderr: %s", i, cases[i].want, r.status, r.err);
        run_free(&r);
        free(text);
    }
    /* the same checks guard every command that takes --vehicle */
    struct bad_case c = {2, false, "m = -1", 2, ""};
    char *text = file_text(&c);
    assert_int_equal(write_file(path, text), 0);
    struct run_result r;
    run_rollabv(&r, "calc", "axle", "--roll", "3", "--vehicle", path, NULL);
    assert_int_equal(r.status, 2);
    assert_int_equal(count_lines(r.err), 1);
    run_free(&r);
    run_rollabv(&r, "vehicle", "--dump", "--vehicle", path, NULL);
    assert_int_equal(r.status, 2);
    assert_int_equal(r.out_len, 0);
    run_free(&r);
    snprintf(path, sizeof path, "%s/none.ini", dir);
    run_rollabv(&r, "vehicle", "--dump", "--vehicle", path, NULL);
    assert_int_equal(r.status, 2);
    assert_non_null(strstr(r.err, "cannot open"));
    run_free(&r);
    free(text);
    rm_rf(dir);
    free(dir);
}

static void test_dump_round_trip(void **state)
{
    (void)state;
    char *dir = make_temp_dir(), path[512];
    snprintf(path, sizeof path, "%s/dump.ini", dir);
    struct run_result r1, r2;
    run_rollabv(&r1, "vehicle", "--dump", NULL);
    assert_int_equal(r1.status, 0);
    assert_int_equal(write_file(path, r1.out), 0);
    run_rollabv(&r2, "vehicle", "--dump", "--vehicle", path, NULL);
    assert_int_equal(r2.status, 0);
    assert_string_equal(r1.out, r2.out);
    /* the dump says where the built-in values come from and gives units */
    assert_non_null(strstr(r1.out, "compact"));
    assert_non_null(strstr(r1.out, "# total mass (kg)\nm = 1250\n"));
    assert_non_null(strstr(r1.out, "# roll stiffness (N m/rad)\n"));
    assert_non_null(strstr(r1.out, "static_camber_deg = -0.5\n"));
    /* the built-in hardpoints as a teacher would type them, no binary tails */
    assert_non_null(strstr(r1.out, "lower_outer = 0.68, 0.14\n"));
    assert_null(strstr(r1.out, "99999"));
    assert_null(strstr(r1.out, "000001"));
    run_free(&r1);
    run_free(&r2);
    rm_rf(dir);
    free(dir);
}

static void test_vehicle_help(void **state)
{
    (void)state;
    static const char *const keys[] = {
        "m",           "h",           "a1",          "a2",
        "Jx",          "Jy",          "Jz",          "Jzx",
        "suspension",  "t",           "tyre_radius", "static_camber_deg",
        "pivot",       "lower_inner", "lower_outer", "upper_inner",
        "upper_outer", "strut_top",   "strut_lower", "k_phi",
        "c_phi",       "C",           "C_gamma",     "k",
        "c",           "m_unsprung"};
    struct run_result r;
    run_rollabv(&r, "vehicle", "--help", NULL);
    assert_int_equal(r.status, 0);
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        char pat[64];
        snprintf(pat, sizeof pat, "\n  %-18s ", keys[i]);
        if (!strstr(r.out, pat))
            fail_msg("key %s is not documented", keys[i]);
    }
    assert_non_null(strstr(r.out, "N m/rad"));
    run_free(&r);
    run_rollabv(&r, "vehicle", NULL);
    assert_int_equal(r.status, 2);
    assert_int_equal(count_lines(r.err), 1);
    run_free(&r);
    run_rollabv(&r, "vehicle", "--dump", "extra", NULL);
    assert_int_equal(r.status, 2);
    run_free(&r);
}

/* The number after "key": in text (first occurrence after `from`). */
static double num(const char *text, const char *key)
{
    char pat[64];
    snprintf(pat, sizeof pat, "\"%s\": ", key);
    const char *p = strstr(text, pat);
    if (!p)
        fail_msg("no key %s", key);
    return strtod(p + strlen(pat), NULL);
}

static void test_calc_vehicle_json(void **state)
{
    (void)state;
    struct run_result r;
    run_rollabv(&r, "calc", "vehicle", "--json", NULL);
    assert_int_equal(r.status, 0);
    static const char *const params[] = {"m",      "h",      "a1",     "a2",     "Jx", "Jy",
                                         "Jz",     "Jzx",    "t1",     "t2",     "q1", "q2",
                                         "k_phi1", "k_phi2", "c_phi1", "c_phi2", "C1", "C2"};
    const char *pp = strstr(r.out, "\"params\": {");
    assert_non_null(pp);
    for (size_t i = 0; i < sizeof params / sizeof params[0]; i++)
        num(pp, params[i]);
    double m = num(pp, "m"), h = num(pp, "h"), a1 = num(pp, "a1"), a2 = num(pp, "a2");
    double q1 = num(pp, "q1"), q2 = num(pp, "q2");
    double kp = num(pp, "k_phi1") + num(pp, "k_phi2");
    /* derived values from the echoed parameters (JSON has 10 significant digits) */
    double l = a1 + a2, d = (q1 * a2 + q2 * a1) / l, H = h - d;
    const char *end = strstr(r.out, "\n  },");
    assert_non_null(end);
    assert_near(num(end, "d"), d, 1e-9);
    assert_near(num(end, "H"), H, 1e-9);
    assert_near(num(end, "Z1"), m * G * a2 / l, 1e-6);
    assert_near(num(end, "Z2"), m * G * a1 / l, 1e-6);
    assert_near(num(end, "roll_gradient"), m * H / (kp - m * G * H), 1e-12);
    assert_non_null(strstr(r.out, "\"vip\": {"));
    assert_non_null(strstr(r.out, "\"M\": [0, "));
    assert_non_null(strstr(r.out, "\"O1\": [0, 0]"));
    assert_non_null(strstr(r.out, "\"wheel_loads\""));
    run_free(&r);

    run_rollabv(&r, "calc", "vehicle", NULL);
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "roll gradient"));
    assert_non_null(strstr(r.out, "deg per g"));
    run_free(&r);
    run_rollabv(&r, "calc", "vehicle", "--help", NULL);
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "\"roll_gradient\""));
    run_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_good_file),         cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_dump_round_trip),   cmocka_unit_test(test_vehicle_help),
        cmocka_unit_test(test_calc_vehicle_json),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
