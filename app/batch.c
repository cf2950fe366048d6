/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* batch.c - see batch.h. */
#define _GNU_SOURCE /* sched_setaffinity */
#include "batch.h"

#include <errno.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli.h"
#include "outfile.h"
#include "render_cairo.h"

enum { MAX_WORKERS = 64, MSG_MAX = 2048 };

/* One result on a worker's pipe: the job, its status, then len bytes of message. */
struct frame {
    size_t job;
    int status;
    int len;
};

int batch_cores(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > MAX_WORKERS ? MAX_WORKERS : (int)n;
}

static int run_in_order(size_t n, batch_job_fn job, batch_done_fn done, void *ctx, int *status)
{
    for (size_t i = 0; i < n; i++)
        status[i] = -1;
    for (size_t i = 0; i < n; i++) {
        status[i] = job(i, ctx);
        if (done)
            done(i, status[i], ctx);
        if (status[i])
            return status[i];
    }
    return 0;
}

/* --- signals: passed on to the workers ------------------------------------------ */

static const int passed_on[] = {SIGTERM, SIGHUP, SIGINT};
#define N_PASSED (sizeof passed_on / sizeof passed_on[0])
static volatile sig_atomic_t n_live;
static pid_t live[MAX_WORKERS];

static void pass_on(int sig)
{
    int saved = errno;
    for (sig_atomic_t i = 0; i < n_live; i++)
        if (live[i] > 0)
            kill(live[i], sig);
    for (sig_atomic_t i = 0; i < n_live; i++) /* their temporary files go first */
        if (live[i] > 0)
            waitpid(live[i], NULL, 0);
    outfile_reraise(sig);
    errno = saved;
}

/* The caller's signal state while workers run: pass_on where the action was the
 * default, the previous actions to put back. */
struct signals {
    sigset_t old;
    struct sigaction prev[N_PASSED];
    bool ours[N_PASSED];
};

/* The signals stay blocked (until signals_unblock) while the workers are made, so
 * that a worker starts with the default actions and the caller's pass_on is in
 * place before any signal is taken. */
static void signals_take(struct signals *g)
{
    sigset_t block;
    sigemptyset(&block);
    for (size_t s = 0; s < N_PASSED; s++)
        sigaddset(&block, passed_on[s]);
    sigprocmask(SIG_BLOCK, &block, &g->old);
    for (size_t s = 0; s < N_PASSED; s++) {
        g->ours[s] = false;
        sigaction(passed_on[s], NULL, &g->prev[s]);
        if (!(g->prev[s].sa_flags & SA_SIGINFO) && g->prev[s].sa_handler == SIG_DFL) {
            struct sigaction sa;
            memset(&sa, 0, sizeof sa);
            sa.sa_handler = pass_on;
            sigfillset(&sa.sa_mask);
            g->ours[s] = sigaction(passed_on[s], &sa, NULL) == 0;
        }
    }
}

static void signals_unblock(const struct signals *g)
{
    sigprocmask(SIG_SETMASK, &g->old, NULL);
}

/* In a new worker: the default actions, unblocked. */
static void signals_child(const struct signals *g)
{
    for (size_t s = 0; s < N_PASSED; s++)
        if (g->ours[s])
            signal(passed_on[s], SIG_DFL);
    signals_unblock(g);
}

static void signals_restore(const struct signals *g)
{
    n_live = 0;
    for (size_t s = 0; s < N_PASSED; s++)
        if (g->ours[s])
            sigaction(passed_on[s], &g->prev[s], NULL);
}

/* --- a worker --------------------------------------------------------------------- */

static void send_all(int fd, const void *p, size_t len)
{
    const char *c = p;
    while (len) {
        ssize_t w = write(fd, c, len);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            _exit(3);
        c += w;
        len -= (size_t)w;
    }
}

/* A worker's pipe and its caught stderr. */
struct sender {
    int fd;
    FILE *mem;
    char *msg;
};

/* Job j's status, with what was said on stderr since the last frame. */
static void send_frame(struct sender *sd, size_t j, int st)
{
    fflush(sd->mem);
    long said = ftell(sd->mem); /* this job's message: from the start to here */
    if (said < 0)
        said = 0;
    struct frame f = {j, st, (int)(said < MSG_MAX ? said : MSG_MAX)};
    send_all(sd->fd, &f, sizeof f);
    if (f.len)
        send_all(sd->fd, sd->msg, (size_t)f.len);
    rewind(sd->mem);
}

/* A file of a job already reported done that could not be put in place: the job
 * failed after all (the first such file says why). */
static void lost_file(long tag, const char *path, int err, void *ctx)
{
    if (err)
        cli_io_error("%s: %s", path, outfile_strerror(err));
    send_frame(ctx, (size_t)tag, 3);
}

/* The jobs in the order they are handed out (largest first) and the next one to
 * take, in memory the workers share with the caller: each worker takes the next
 * job when it is free, so the work evens out whatever a job turns out to cost.
 * stop is set once a job has failed: no more are taken. */
struct queue {
    atomic_size_t next;
    atomic_bool stop;
    size_t n;
    size_t order[]; /* n entries */
};

static void worker(int fd, struct queue *q, batch_job_fn job, void *ctx)
{
    /* what a job says on stderr is caught and sent with its status */
    struct sender sd = {fd, NULL, NULL};
    size_t msg_size = 0;
    sd.mem = open_memstream(&sd.msg, &msg_size);
    if (!sd.mem)
        _exit(3);
    stderr = sd.mem;
    /* the files are put in place at the end, all at once (figures/outfile.h) */
    render_defer_begin();
    while (!atomic_load(&q->stop)) {
        size_t k = atomic_fetch_add(&q->next, 1);
        if (k >= q->n)
            break;
        size_t j = q->order[k];
        render_defer_tag((long)j);
        int st = job(j, ctx);
        send_frame(&sd, j, st);
        if (st) {
            atomic_store(&q->stop, true); /* the caller stops everything at the first failure */
            break;
        }
    }
    render_defer_end(lost_file, &sd);
    _exit(0);
}

/* --- the caller ------------------------------------------------------------------- */

/* The lines the workers' jobs said, each said once: a warning that every worker
 * gives (a missing font) reaches the user once, as from one process. */
struct said {
    char text[MSG_MAX];
    size_t len;
};

static void say_once(struct said *s, const char *msg, size_t len)
{
    for (size_t a = 0; a < len;) {
        size_t b = a;
        while (b < len && msg[b] != '\n')
            b++;
        if (b < len)
            b++; /* with its newline */
        bool seen = false;
        for (size_t k = 0; k + (b - a) <= s->len && !seen; k++)
            seen = (k == 0 || s->text[k - 1] == '\n') && memcmp(s->text + k, msg + a, b - a) == 0;
        if (!seen) {
            fwrite(msg + a, 1, b - a, stderr);
            if (s->len + (b - a) <= sizeof s->text) {
                memcpy(s->text + s->len, msg + a, b - a);
                s->len += b - a;
            }
        }
        a = b;
    }
}

/* The jobs largest first (equal weights keep their order). */
static void largest_first(size_t n, const double *weight, size_t *order)
{
    for (size_t i = 0; i < n; i++)
        order[i] = i;
    for (size_t i = 1; i < n && weight; i++) /* insertion sort: a few dozen figures */
        for (size_t k = i; k > 0 && weight[order[k - 1]] < weight[order[k]]; k--) {
            size_t t = order[k];
            order[k] = order[k - 1];
            order[k - 1] = t;
        }
}

/* Read one whole frame (and its message) from fd: 1, 0 at the end, -1 on error. */
static int read_frame(int fd, struct frame *f, char *msg)
{
    size_t got = 0;
    while (got < sizeof *f) {
        ssize_t r = read(fd, (char *)f + got, sizeof *f - got);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            return got ? -1 : 0;
        got += (size_t)r;
    }
    if (f->len < 0 || f->len > MSG_MAX)
        return -1;
    for (got = 0; got < (size_t)f->len;) {
        ssize_t r = read(fd, msg + got, (size_t)f->len - got);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            return -1;
        got += (size_t)r;
    }
    return 1;
}

/* The workers of one batch_run: their pipes (-1 once read to the end) and pids (live). */
struct pool {
    int fds[MAX_WORKERS];
    int nw;
    struct signals sig;
    struct queue *q;
    int *from; /* the worker each job's result came from (-1: none yet) */
};

/* Worker number w of n kept on a core of its own, the w-th the process may use,
 * when there are exactly as many cores as workers (the default): the threads the
 * font library starts for each new font size then run on their worker's core, which
 * waits for them, instead of waiting for a turn on the other one (about 5 % of the
 * figure set's time).  With cores to spare nothing is pinned, so that two runs at
 * once do not crowd onto the same few. */
static void own_core(int w, int n)
{
    cpu_set_t allowed, one;
    if (sched_getaffinity(0, sizeof allowed, &allowed) != 0 || CPU_COUNT(&allowed) != n)
        return;
    CPU_ZERO(&one);
    for (int c = 0, seen = 0; c < CPU_SETSIZE; c++)
        if (CPU_ISSET(c, &allowed) && seen++ == w) {
            CPU_SET(c, &one);
            sched_setaffinity(0, sizeof one, &one);
            return;
        }
}

/* Fork worker w of n, which takes jobs from q; 0 or the exit status after the
 * message. */
static int start_worker(struct pool *pl, int n, struct queue *q, batch_job_fn job, void *ctx)
{
    int p[2];
    if (pipe(p) != 0)
        return cli_io_error("figures: cannot start a worker: %s", strerror(errno));
    pid_t parent = getpid();
    pid_t pid = fork();
    if (pid == 0) {
        /* a worker does not outlive the caller, even one killed outright */
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent)
            _exit(3);
        close(p[0]);
        for (int k = 0; k < pl->nw; k++)
            close(pl->fds[k]);
        own_core(pl->nw, n);
        signals_child(&pl->sig);
        worker(p[1], q, job, ctx);
    }
    close(p[1]);
    if (pid < 0) {
        close(p[0]);
        return cli_io_error("figures: cannot start a worker: %s", strerror(errno));
    }
    live[pl->nw] = pid;
    pl->fds[pl->nw++] = p[0];
    n_live = pl->nw;
    return 0;
}

/* Every worker started; 0 or the exit status of the first that could not be. */
static int start_all(struct pool *pl, int workers, struct queue *q, batch_job_fn job, void *ctx)
{
    int rc = 0;
    signals_take(&pl->sig);
    fflush(stdout);
    fflush(stderr);
    for (int w = 0; w < workers && !rc; w++)
        rc = start_worker(pl, workers, q, job, ctx);
    signals_unblock(&pl->sig);
    return rc;
}

/* The frames of the workers that poll() found ready; *stopped and *first_fail as
 * collect() keeps them.  Returns how many pipes ended. */
static int read_ready(struct pool *pl, const struct pollfd *pf, size_t n, batch_done_fn done,
                      void *ctx, int *status, struct said *said, bool *stopped, int *first_fail)
{
    int ended = 0;
    char msg[MSG_MAX];
    for (int w = 0; w < pl->nw; w++) {
        if (pl->fds[w] < 0 || !(pf[w].revents & (POLLIN | POLLHUP | POLLERR)))
            continue;
        struct frame f;
        int got = read_frame(pl->fds[w], &f, msg);
        if (got <= 0 || f.job >= n) {
            close(pl->fds[w]);
            pl->fds[w] = -1;
            ended++;
            continue;
        }
        status[f.job] = f.status;
        pl->from[f.job] = w;
        if (*stopped)
            continue; /* after the first failure: nothing more is said */
        if (f.len)
            say_once(said, msg, (size_t)f.len);
        if (done)
            done(f.job, f.status, ctx);
        if (f.status) {
            *first_fail = f.status;
            *stopped = true;
            /* no job is taken after it; those under way end and are put in place */
            atomic_store(&pl->q->stop, true);
        }
    }
    return ended;
}

/* Results as they come until every pipe has ended; the first failure is said and
 * stops the others.  Returns the first failure's status (rc when the start failed). */
static int collect(struct pool *pl, size_t n, batch_done_fn done, void *ctx, int *status, int rc,
                   bool *stopped)
{
    int first_fail = rc, open_fds = pl->nw;
    struct said said = {0};
    *stopped = rc != 0;
    if (*stopped)
        atomic_store(&pl->q->stop, true);
    while (open_fds > 0) {
        struct pollfd pf[MAX_WORKERS];
        for (int w = 0; w < pl->nw; w++)
            pf[w] = (struct pollfd){.fd = pl->fds[w], .events = POLLIN};
        if (poll(pf, (nfds_t)pl->nw, -1) < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        open_fds -= read_ready(pl, pf, n, done, ctx, status, &said, stopped, &first_fail);
    }
    return first_fail;
}

/* Wait for every worker; a worker that died unasked is a failure of its own, and
 * the jobs it had reported done did not reach their files (they were to be put in
 * place at its end): they count as not run. */
static int reap(const struct pool *pl, size_t n, int *status, bool stopped, int first_fail)
{
    for (int w = 0; w < pl->nw; w++) {
        int ws = 0;
        while (waitpid(live[w], &ws, 0) < 0 && errno == EINTR)
            ;
        bool clean = WIFEXITED(ws) && WEXITSTATUS(ws) == 0;
        for (size_t j = 0; j < n && !clean; j++)
            if (pl->from[j] == w && status[j] == 0)
                status[j] = -1;
        if (!clean && !stopped && !first_fail) {
            first_fail = cli_io_error("figures: a worker process ended (%s %d) before its "
                                      "figures were done",
                                      WIFSIGNALED(ws) ? "signal" : "status",
                                      WIFSIGNALED(ws) ? WTERMSIG(ws) : WEXITSTATUS(ws));
        }
    }
    return first_fail;
}

int batch_run(size_t n, const double *weight, int workers, batch_job_fn job, batch_done_fn done,
              void *ctx, int *status)
{
    if (workers > MAX_WORKERS)
        workers = MAX_WORKERS;
    if ((size_t)workers > n)
        workers = (int)n;
    if (workers <= 1)
        return run_in_order(n, job, done, ctx, status);

    size_t qsize = sizeof(struct queue) + n * sizeof(size_t);
    struct queue *q = mmap(NULL, qsize, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (q == MAP_FAILED)
        return run_in_order(n, job, done, ctx, status);
    atomic_init(&q->next, 0);
    atomic_init(&q->stop, false);
    q->n = n;
    largest_first(n, weight, q->order);
    for (size_t i = 0; i < n; i++)
        status[i] = -1;

    int *from = malloc(n * sizeof *from);
    if (!from) {
        munmap(q, qsize);
        return run_in_order(n, job, done, ctx, status);
    }
    for (size_t i = 0; i < n; i++)
        from[i] = -1;
    struct pool pl = {.nw = 0, .q = q, .from = from};
    bool stopped;
    int rc = start_all(&pl, workers, q, job, ctx);
    rc = collect(&pl, n, done, ctx, status, rc, &stopped);
    rc = reap(&pl, n, status, stopped, rc);
    signals_restore(&pl.sig);
    for (size_t i = 0; i < n && !rc; i++)
        if (status[i] != 0) /* a job that never reported */
            rc = cli_io_error("figures: a figure was not drawn");
    free(from);
    munmap(q, qsize);
    return rc;
}
