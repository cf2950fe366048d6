/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* test_tui_help_scroll.c - the help on a short screen: at 80x24 it does not fit, so
 * it scrolls (Down, PgDn) instead of losing its end, says so in its footer, and any
 * other key still goes back.  The rows looked for are the last of each help: the
 * progress keys under the menu's help, the snapping keys under the ruler's.  And a
 * lesson's help lists the ruler's and the run's keys only in steps that have them. */
#include <setjmp.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "fixtures.h"
#include "pty.h"

#define WAIT 8000

static void test_menu_help_scrolls(void **state)
{
    struct tui_fixture *f = *state;
    const char *env[] = {f->xdg, "LC_ALL=C.UTF-8", "ROLLAB_LESSONS=", NULL};
    const char *args[] = {"lessons", NULL};
    struct pty_term *t = pty_open(args, env, 80, 24);
    assert_non_null(t);
    tui_expect(t, "Exercise 9.9.1", WAIT);
    assert_int_equal(pty_send(t, "?"), 0);
    tui_expect(t, "rollab - keys", WAIT);
    tui_expect(t, "PgDn PgUp  more", WAIT); /* the footer comes last */
    assert_false(pty_has(t, "reset all progress"));
    for (int i = 0; i < 40; i++)
        assert_int_equal(pty_send(t, "j"), 0);
    tui_expect(t, "reset all progress", WAIT);
    assert_int_equal(pty_send(t, "x"), 0); /* any other key: back to the menu */
    tui_expect(t, "Exercise 9.9.1", WAIT);
    assert_true(pty_wait_gone(t, "rollab - keys", WAIT));
    assert_int_equal(pty_send(t, "Q"), 0);
    assert_int_equal(pty_close(t, WAIT), 0);
}

static void test_ruler_help_scrolls(void **state)
{
    struct tui_fixture *f = *state;
    const char *env[] = {f->xdg, "LC_ALL=C.UTF-8", "ROLLAB_LESSONS=", NULL};
    const char *args[] = {"lessons", "8", NULL};
    struct pty_term *t = pty_open(args, env, 80, 24);
    assert_non_null(t);
    tui_expect(t, "Lesson 8", WAIT);
    assert_int_equal(pty_send(t, "n"), 0);
    tui_expect(t, "step 2 of", WAIT);
    assert_int_equal(pty_send(t, "m"), 0);
    tui_expect(t, "cursor", WAIT);
    assert_int_equal(pty_send(t, "?"), 0);
    tui_expect(t, "With the ruler", WAIT);
    tui_expect(t, "PgDn PgUp  more", WAIT);
    assert_false(pty_has(t, "snap")); /* below the screen's end */
    /* a line at a time (Down), each step waited for, until the snapping keys show:
     * they stay in view for a screenful of steps, so a screen read while curses is
     * still redrawing (row 2 first) cannot make the test miss them; at the end of
     * the help the rows stop changing */
    bool seen = false;
    for (int line = 0; line < 80 && !seen; line++) {
        char was[512];
        pty_row(t, 2, was, sizeof was);
        assert_int_equal(pty_send(t, "j"), 0);
        bool moved = pty_wait_row_change(t, 2, was, 2000);
        seen = pty_has(t, "snap") || pty_wait_text(t, "snap", moved ? 50 : 2000);
        if (!moved)
            break;
    }
    if (!seen)
        tui_dump(t);
    assert_true(seen);
    assert_int_equal(pty_send(t, "Q"), 0);
    assert_int_equal(pty_close(t, WAIT), 0);
}

/* The help of a lesson step: whether it lists the ruler's key and the run's keys. */
static void expect_step_help(struct tui_fixture *f, const char *lesson, int nexts, bool ruler,
                             bool run)
{
    const char *env[] = {f->xdg, "LC_ALL=C.UTF-8", "ROLLAB_LESSONS=", NULL};
    const char *args[] = {"lessons", lesson, NULL};
    struct pty_term *t = pty_open(args, env, 120, 40);
    assert_non_null(t);
    tui_expect(t, "Lesson ", WAIT);
    for (int i = 0; i < nexts; i++) {
        char want[32];
        snprintf(want, sizeof want, "step %d of", i + 2);
        assert_int_equal(pty_send(t, "n"), 0);
        tui_expect(t, want, WAIT);
    }
    assert_int_equal(pty_send(t, "?"), 0);
    tui_expect(t, "rollab - keys", WAIT);
    /* what must be there is waited for; what must not, looked for once the footer
     * (the last row drawn) is there */
    tui_expect(t, "this help", WAIT);
    if (ruler)
        tui_expect(t, "ruler and protractor", WAIT);
    if (run) {
        tui_expect(t, "run the steer again", WAIT);
        tui_expect(t, "pause / resume run", WAIT);
    }
    tui_expect(t, "back to where you were", WAIT);
    if (!ruler)
        assert_false(pty_has(t, "ruler and protractor"));
    if (!run)
        assert_false(pty_has(t, "run the steer again") || pty_has(t, "pause / resume run"));
    assert_int_equal(pty_send(t, "Q"), 0);
    assert_int_equal(pty_close(t, WAIT), 0);
}

static void test_step_help_lists_what_works(void **state)
{
    struct tui_fixture *f = *state;
    expect_step_help(f, "1", 0, false, false); /* frames: neither */
    expect_step_help(f, "7", 0, false, true);  /* the live step steer */
    expect_step_help(f, "8", 1, true, false);  /* the exercise with the ruler */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_menu_help_scrolls, tui_fixture_setup,
                                        tui_fixture_teardown),
        cmocka_unit_test_setup_teardown(test_ruler_help_scrolls, tui_fixture_setup,
                                        tui_fixture_teardown),
        cmocka_unit_test_setup_teardown(test_step_help_lists_what_works, tui_fixture_setup,
                                        tui_fixture_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
