/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* test_batch.c - jobs run by worker processes (app/batch.h) and `figures --jobs`:
 * every job runs once, a failure is one message and the status of the first
 * failing job, a line every worker says is said once, and the figures drawn by
 * two workers are pixel for pixel those drawn by one, listed in the same order. */
#define _GNU_SOURCE /* sched_getaffinity */
#include <sched.h>
#include <dirent.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "batch.h"
#include "harness.h"
#include "png_meta.h"

/* Each job appends its number to a file of its own, so the test can count runs. */
struct ctx {
    const char *dir;
    int fail_at; /* job that fails with status 3, or -1 */
    int wait_at; /* job that waits until every other job has run, or -1 (0 means -1) */
    int kill_at; /* job whose worker dies (SIGKILL) once it has said which it is (0: none) */
    size_t n;
    bool warn; /* every job says the same warning */
    int done_calls;
};

static int job(size_t i, void *p)
{
    struct ctx *c = p;
    char path[600];
    snprintf(path, sizeof path, "%s/job-%zu", c->dir, i);
    FILE *f = fopen(path, "a");
    if (!f)
        return 4;
    fputs("ran\n", f);
    fclose(f);
    if (c->kill_at > 0 && (int)i == c->kill_at - 1) {
        snprintf(path, sizeof path, "%s/killed-pid", c->dir);
        FILE *k = fopen(path, "w");
        if (k) {
            fprintf(k, "%ld\n", (long)getpid());
            fclose(k);
        }
        raise(SIGKILL);
    }
    snprintf(path, sizeof path, "%s/pid-%zu", c->dir, i);
    FILE *pf = fopen(path, "w");
    if (pf) {
        fprintf(pf, "%ld\n", (long)getpid());
        fclose(pf);
    }
    /* the long job: it ends once every other one is done, which only a worker that
     * is free takes on (a fixed share of the jobs per worker would wait for ever) */
    for (int tries = 0; c->wait_at > 0 && (int)i == c->wait_at - 1 && tries < 1000; tries++) {
        size_t ran = 0;
        for (size_t k = 0; k < c->n; k++) {
            snprintf(path, sizeof path, "%s/job-%zu", c->dir, k);
            ran += access(path, F_OK) == 0;
        }
        if (ran == c->n)
            break;
        if (tries == 999)
            return 5;
        usleep(10000);
    }
    if (c->warn)
        fputs("rollab: warning: the same for every job\n", stderr);
    if ((int)i == c->fail_at) {
        fprintf(stderr, "rollab: job %zu failed\n", i);
        return 3;
    }
    return 0;
}

static void done(size_t i, int status, void *p)
{
    (void)i;
    (void)status;
    ((struct ctx *)p)->done_calls++;
}

/* Run batch_run with stderr caught in a file; returns what it said. */
static char *run_caught(size_t n, const double *w, int workers, struct ctx *c, int *rc, int *status)
{
    char path[600];
    snprintf(path, sizeof path, "%s/stderr", c->dir);
    fflush(stderr);
    int saved = dup(2);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    dup2(fileno(f), 2);
    *rc = batch_run(n, w, workers, job, done, c, status);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    fclose(f);
    return read_file(path, NULL);
}

static int runs_of(const char *dir, size_t i)
{
    char path[600];
    snprintf(path, sizeof path, "%s/job-%zu", dir, i);
    char *s = read_file(path, NULL);
    int n = s ? count_lines(s) : 0;
    free(s);
    return n;
}

static void test_every_job_once(void **state)
{
    (void)state;
    char *dir = make_temp_dir();
    struct ctx c = {.dir = dir, .fail_at = -1};
    double w[9] = {1, 9, 2, 8, 3, 7, 4, 6, 5};
    int status[9], rc;
    char *err = run_caught(9, w, 2, &c, &rc, status);
    assert_int_equal(rc, 0);
    assert_string_equal(err, "");
    assert_int_equal(c.done_calls, 9);
    for (size_t i = 0; i < 9; i++) {
        assert_int_equal(status[i], 0);
        assert_int_equal(runs_of(dir, i), 1);
    }
    free(err);
    rm_rf(dir);
    free(dir);
}

/* A job that takes long does not hold back the others: they all go to the worker
 * that is free (here the first job lasts until all the others have run). */
static void test_free_worker_takes_the_rest(void **state)
{
    (void)state;
    char *dir = make_temp_dir();
    struct ctx c = {.dir = dir, .fail_at = -1, .wait_at = 1, .n = 9};
    int status[9], rc;
    char *err = run_caught(9, NULL, 2, &c, &rc, status);
    assert_int_equal(rc, 0);
    for (size_t i = 0; i < 9; i++) {
        assert_int_equal(status[i], 0);
        assert_int_equal(runs_of(dir, i), 1);
    }
    free(err);
    rm_rf(dir);
    free(dir);
}

/* A job that writes down its worker and the cores that worker may use. */
static int where_job(size_t i, void *p)
{
    struct ctx *c = p;
    char path[600];
    snprintf(path, sizeof path, "%s/where-%zu", c->dir, i);
    FILE *f = fopen(path, "w");
    cpu_set_t set;
    if (!f || sched_getaffinity(0, sizeof set, &set) != 0)
        return 4;
    int first = -1;
    for (int k = 0; k < CPU_SETSIZE && first < 0; k++)
        if (CPU_ISSET(k, &set))
            first = k;
    fprintf(f, "%ld %d %d\n", (long)getpid(), CPU_COUNT(&set), first);
    fclose(f);
    return 0;
}

/* With exactly as many cores as workers each worker keeps to a core of its own;
 * with more workers than cores (or fewer) none is held to one. */
static void test_workers_own_cores(void **state)
{
    (void)state;
    cpu_set_t mine;
    assert_int_equal(sched_getaffinity(0, sizeof mine, &mine), 0);
    int ncpu = CPU_COUNT(&mine);
    for (int workers = 2; workers <= 3; workers++) {
        char *dir = make_temp_dir();
        struct ctx c = {.dir = dir, .fail_at = -1};
        int status[12];
        assert_int_equal(batch_run(12, NULL, workers, where_job, NULL, &c, status), 0);
        long pid[12];
        int count[12], cpu[12];
        for (size_t i = 0; i < 12; i++) {
            char path[600];
            snprintf(path, sizeof path, "%s/where-%zu", dir, i);
            char *s = read_file(path, NULL);
            assert_non_null(s);
            assert_int_equal(sscanf(s, "%ld %d %d", &pid[i], &count[i], &cpu[i]), 3);
            free(s);
            assert_true(pid[i] != (long)getpid()); /* in a worker */
            assert_int_equal(count[i], workers == ncpu ? 1 : ncpu);
            for (size_t k = 0; k < i && workers == ncpu; k++)
                assert_true((pid[k] == pid[i]) == (cpu[k] == cpu[i]));
        }
        rm_rf(dir);
        free(dir);
    }
}

static void test_failure_is_one_message(void **state)
{
    (void)state;
    char *dir = make_temp_dir();
    struct ctx c = {.dir = dir, .fail_at = 4, .warn = true};
    int status[8], rc;
    char *err = run_caught(8, NULL, 3, &c, &rc, status);
    assert_int_equal(rc, 3);
    assert_int_equal(status[4], 3);
    assert_non_null(strstr(err, "rollab: job 4 failed\n"));
    /* the warning every worker gave is there once; no other failure is said */
    const char *wline = "rollab: warning: the same for every job\n";
    const char *first = strstr(err, wline);
    assert_non_null(first);
    assert_null(strstr(first + 1, wline));
    assert_int_equal(count_lines(err), 2);
    for (size_t i = 0; i < 8; i++)
        assert_true(runs_of(dir, i) <= 1);
    free(err);
    rm_rf(dir);
    free(dir);
}

static long pid_in(const char *dir, const char *name)
{
    char path[600];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    char *s = read_file(path, NULL);
    long pid = s ? atol(s) : -1;
    free(s);
    return pid;
}

/* A worker that dies: the jobs it had reported done count as not run (their files
 * were to be put in place at its end), and the run fails. */
static void test_dead_worker_jobs_not_run(void **state)
{
    (void)state;
    char *dir = make_temp_dir();
    struct ctx c = {.dir = dir, .fail_at = -1, .kill_at = 5};
    int status[10], rc;
    char *err = run_caught(10, NULL, 2, &c, &rc, status);
    assert_int_equal(rc, 3);
    assert_non_null(strstr(err, "worker process ended"));
    long dead = pid_in(dir, "killed-pid");
    assert_true(dead > 0);
    assert_int_equal(status[4], -1);
    for (size_t i = 0; i < 10; i++) {
        char name[32];
        snprintf(name, sizeof name, "pid-%zu", i);
        if (status[i] == 0) /* done: by the worker that lived */
            assert_true(pid_in(dir, name) != dead);
    }
    free(err);
    rm_rf(dir);
    free(dir);
}

static void test_one_worker_in_order(void **state)
{
    (void)state;
    char *dir = make_temp_dir();
    struct ctx c = {.dir = dir, .fail_at = 2};
    int status[5], rc;
    char *err = run_caught(5, NULL, 1, &c, &rc, status);
    assert_int_equal(rc, 3);
    /* in order, stopping at the first failure: 0, 1, 2 ran, 3 and 4 did not */
    assert_int_equal(runs_of(dir, 1), 1);
    assert_int_equal(runs_of(dir, 2), 1);
    assert_int_equal(runs_of(dir, 3), 0);
    assert_int_equal(status[3], -1);
    free(err);
    rm_rf(dir);
    free(dir);
}

static void test_figures_jobs_same_bytes(void **state)
{
    (void)state;
    char *dir = make_temp_dir();
    char one[600], two[600];
    snprintf(one, sizeof one, "%s/one", dir);
    snprintf(two, sizeof two, "%s/two", dir);
    struct run_result r1, r2;
    assert_int_equal(run_rollabv(&r1, "figures", "--out", one, "--dpi", "80", "--jobs", "1", NULL),
                     0);
    assert_int_equal(run_rollabv(&r2, "figures", "--out", two, "--dpi", "80", "--jobs", "2", NULL),
                     0);
    assert_int_equal(r1.status, 0);
    assert_int_equal(r2.status, 0);
    /* the same list, in the same order, but for the folder's name */
    int n = count_lines(r1.out);
    assert_int_equal(count_lines(r2.out), n);
    assert_true(n >= 10);
    const char *a = r1.out, *b = r2.out;
    for (int i = 0; i < n; i++) {
        /* the file name: after the last '/' of this line */
        char la_[900], lb_[900], fa[128], fb[128];
        sscanf(a, "%899s", la_);
        sscanf(b, "%899s", lb_);
        sscanf(strrchr(la_, '/') + 1, "%127s", fa);
        sscanf(strrchr(lb_, '/') + 1, "%127s", fb);
        assert_string_equal(fa, fb);
        char pa[800], pb[800];
        snprintf(pa, sizeof pa, "%s/%s", one, fa);
        snprintf(pb, sizeof pb, "%s/%s", two, fb);
        /* the same image and text chunks; only the command line each file
         * records to be made again (--out, --jobs) differs */
        struct png_meta_image ia, ib;
        assert_int_equal(png_meta_read(pa, &ia), RB_OK);
        assert_int_equal(png_meta_read(pb, &ib), RB_OK);
        assert_int_equal(ia.width, ib.width);
        assert_int_equal(ia.height, ib.height);
        assert_memory_equal(ia.rgb, ib.rgb, (size_t)ia.width * (size_t)ia.height * 3);
        assert_int_equal(ia.ntexts, ib.ntexts);
        for (size_t k = 0; k < ia.ntexts; k++) {
            assert_string_equal(ia.keys[k], ib.keys[k]);
            if (strcmp(ia.keys[k], "Comment") != 0)
                assert_string_equal(ia.texts[k], ib.texts[k]);
        }
        png_meta_free(&ia);
        png_meta_free(&ib);
        a = strchr(a, '\n') + 1;
        b = strchr(b, '\n') + 1;
    }
    run_free(&r1);
    run_free(&r2);
    rm_rf(dir);
    free(dir);
}

/* A figure that cannot be written (a folder in its place) fails the run with one
 * line naming it, whatever the other workers do. */
static void test_figures_jobs_failure(void **state)
{
    (void)state;
    char *dir = make_temp_dir();
    char blocked[700];
    snprintf(blocked, sizeof blocked, "%s/fig-9.4.png", dir);
    assert_int_equal(mkdir(blocked, 0755), 0);
    struct run_result r;
    assert_int_equal(
        run_rollabv(&r, "figures", "--out", dir, "--dpi", "60", "--jobs", "2", "--quiet", NULL), 0);
    assert_int_equal(r.status, 3);
    assert_int_equal(count_lines(r.err), 1);
    assert_non_null(strstr(r.err, "fig-9.4.png"));
    run_free(&r);
    /* listed: every file the run says it wrote is there, whole; no temporary file
     * is left beside them */
    assert_int_equal(run_rollabv(&r, "figures", "--out", dir, "--dpi", "60", "--jobs", "2", NULL),
                     0);
    assert_int_equal(r.status, 3);
    int listed = 0;
    for (char *line = r.out; line && *line;) {
        char *nl = strchr(line, '\n');
        if (nl)
            *nl = '\0';
        struct png_meta_image img;
        assert_int_equal(png_meta_read(line, &img), RB_OK);
        png_meta_free(&img);
        listed++;
        line = nl ? nl + 1 : NULL;
    }
    assert_true(listed < 13);
    DIR *d = opendir(dir);
    assert_non_null(d);
    for (struct dirent *e; (e = readdir(d));)
        assert_false(e->d_name[0] == '.' && strncmp(e->d_name, ".fig-", 5) == 0);
    closedir(d);
    run_free(&r);
    rm_rf(dir);
    free(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_job_once),
        cmocka_unit_test(test_free_worker_takes_the_rest),
        cmocka_unit_test(test_workers_own_cores),
        cmocka_unit_test(test_failure_is_one_message),
        cmocka_unit_test(test_dead_worker_jobs_not_run),
        cmocka_unit_test(test_one_worker_in_order),
        cmocka_unit_test(test_figures_jobs_same_bytes),
        cmocka_unit_test(test_figures_jobs_failure),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
