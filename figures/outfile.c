/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
#define _GNU_SOURCE /* sync_file_range: a file's write-back started without waiting */
#include "outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <limits.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#ifndef NAME_MAX
#define NAME_MAX 255
#endif

/* Symlinks followed at most, as the kernel does (ELOOP beyond). */
#define MAX_LINKS 40

/* --- temporary files removed on a signal ------------------------------------------ */

/* The live temporary names, for the handler.  The handler may run on any thread
 * (the font library starts some), so a slot's name is written before the slot is
 * armed, and the slot is armed before the file is created: a signal at any moment
 * finds every file that may exist.  (A name armed for an open() that then fails
 * with EEXIST is someone else's file: removing it would take a collision of 36
 * random bits and a signal in the same microsecond.)  The names live here, never
 * freed, so the handler never reads freed memory.  More files at once than slots
 * (rollab has one) would only lose the clean-up of the extra ones. */
#define MAX_DEFERRED 64 /* files whose commit waits for outfile_defer_end */
#define MAX_LIVE     (MAX_DEFERRED + 8)
enum { SLOT_FREE, SLOT_TAKEN, SLOT_ARMED };
static const int caught[] = {SIGTERM, SIGHUP, SIGINT};
#define NCAUGHT (sizeof caught / sizeof caught[0])
static char live_name[MAX_LIVE][PATH_MAX];
static atomic_int live_state[MAX_LIVE];
static int nlive;
static bool installed[NCAUGHT];

static void on_signal(int sig)
{
    for (int i = 0; i < MAX_LIVE; i++)
        if (atomic_load(&live_state[i]) == SLOT_ARMED)
            unlink(live_name[i]);
    outfile_reraise(sig);
}

void outfile_reraise(int sig)
{
    /* the default action, the signal raised again and delivered now: the handler's
     * mask would otherwise hold it until the handler returns */
    struct sigaction dfl;
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, NULL);
    raise(sig);
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, sig);
    sigprocmask(SIG_UNBLOCK, &s, NULL);
}

static void block_caught(sigset_t *old)
{
    sigset_t s;
    sigemptyset(&s);
    for (size_t i = 0; i < NCAUGHT; i++)
        sigaddset(&s, caught[i]);
    sigprocmask(SIG_BLOCK, &s, old);
}

/* The handler goes in only where the signal's action is the default (ending the
 * process): a program's own handler (the lesson player's) stays in charge. */
static void install_handlers(void)
{
    for (size_t i = 0; i < NCAUGHT; i++) {
        struct sigaction cur;
        if (sigaction(caught[i], NULL, &cur) != 0 || (cur.sa_flags & SA_SIGINFO) ||
            cur.sa_handler != SIG_DFL)
            continue;
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        for (size_t k = 0; k < NCAUGHT; k++)
            sigaddset(&sa.sa_mask, caught[k]);
        installed[i] = sigaction(caught[i], &sa, NULL) == 0;
    }
}

static void remove_handlers(void)
{
    for (size_t i = 0; i < NCAUGHT; i++) {
        struct sigaction cur;
        if (installed[i] && sigaction(caught[i], NULL, &cur) == 0 && !(cur.sa_flags & SA_SIGINFO) &&
            cur.sa_handler == on_signal) {
            struct sigaction dfl;
            memset(&dfl, 0, sizeof dfl);
            dfl.sa_handler = SIG_DFL;
            sigemptyset(&dfl.sa_mask);
            sigaction(caught[i], &dfl, NULL);
        }
        installed[i] = false;
    }
}

/* A slot for a temporary file about to be made, the handlers in place before it;
 * -1 when all are taken. */
static int live_take(void)
{
    sigset_t old;
    block_caught(&old);
    int slot = -1;
    for (int i = 0; i < MAX_LIVE && slot < 0; i++) {
        int expect = SLOT_FREE;
        if (atomic_compare_exchange_strong(&live_state[i], &expect, SLOT_TAKEN))
            slot = i;
    }
    if (slot >= 0 && nlive++ == 0)
        install_handlers();
    sigprocmask(SIG_SETMASK, &old, NULL);
    return slot;
}

/* Name the file the slot stands for, from now on removed by a signal. */
static void live_arm(int slot, const char *name)
{
    if (slot < 0 || strlen(name) >= PATH_MAX)
        return;
    atomic_store(&live_state[slot], SLOT_TAKEN);
    memcpy(live_name[slot], name, strlen(name) + 1);
    atomic_store(&live_state[slot], SLOT_ARMED);
}

static void live_disarm(int slot)
{
    if (slot >= 0)
        atomic_store(&live_state[slot], SLOT_TAKEN);
}

/* The file is renamed or removed: the slot is free, the handlers gone with the last. */
static void live_release(int slot)
{
    if (slot < 0)
        return;
    sigset_t old;
    block_caught(&old);
    atomic_store(&live_state[slot], SLOT_FREE);
    if (--nlive == 0)
        remove_handlers();
    sigprocmask(SIG_SETMASK, &old, NULL);
}

/* --- names -------------------------------------------------------------------------- */

bool outfile_is_stdout(const char *path)
{
    return path && strcmp(path, "-") == 0;
}

/* The descriptor a name stands for when it is one of this process's own
 * (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N), else -1.  Those are
 * written through the descriptor: renaming over them would replace the symlink. */
static int fd_name(const char *p)
{
    if (strcmp(p, "/dev/stdout") == 0)
        return 1;
    if (strcmp(p, "/dev/stderr") == 0)
        return 2;
    const char *n = strncmp(p, "/dev/fd/", 8) == 0          ? p + 8
                    : strncmp(p, "/proc/self/fd/", 14) == 0 ? p + 14
                                                            : NULL;
    if (!n || *n < '0' || *n > '9')
        return -1;
    char *end;
    long v = strtol(n, &end, 10);
    return *end || v > INT_MAX ? -1 : (int)v;
}

/* The length of p's folder part with its slash (0 when none): the name follows. */
static size_t dir_len(const char *p)
{
    const char *slash = strrchr(p, '/');
    return slash ? (size_t)(slash - p) + 1 : 0;
}

static char *dir_of(const char *p)
{
    size_t n = dir_len(p);
    return n ? strndup(p, n) : strdup(".");
}

/* The name path finally writes to: symlinks followed (a relative link from its own
 * folder) until a name that is no symlink or does not exist.  *fd is set to the
 * descriptor when the chain reaches one of fd_name's.  malloc'd, or NULL (errno). */
static char *resolve(const char *path, int *fd)
{
    *fd = -1;
    char *cur = strdup(path);
    for (int hops = 0; cur; hops++) {
        if ((*fd = fd_name(cur)) >= 0)
            return cur;
        struct stat st;
        if (lstat(cur, &st) != 0 || !S_ISLNK(st.st_mode))
            return cur; /* not there yet, or no link: the kernel says the rest */
        if (hops == MAX_LINKS) {
            free(cur);
            errno = ELOOP;
            return NULL;
        }
        size_t cap = (size_t)(st.st_size > 0 ? st.st_size : PATH_MAX) + 1;
        char *t = malloc(cap);
        ssize_t n = t ? readlink(cur, t, cap) : -1;
        if (n < 0 || (size_t)n >= cap) {
            int e = !t ? ENOMEM : n < 0 ? errno : ENAMETOOLONG;
            free(t);
            free(cur);
            errno = e;
            return NULL;
        }
        t[n] = '\0';
        char *next;
        size_t d = dir_len(cur);
        if (t[0] == '/' || d == 0) {
            next = t;
        } else {
            next = malloc(d + (size_t)n + 1);
            if (next) {
                memcpy(next, cur, d);
                memcpy(next + d, t, (size_t)n + 1);
            }
            free(t);
        }
        free(cur);
        cur = next;
    }
    errno = ENOMEM;
    return NULL;
}

/* --- the temporary file ------------------------------------------------------------- */

static uint64_t rnd_next(void)
{
    static uint64_t s;
    if (!s) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        s = ((uint64_t)getpid() << 32) ^ (uint64_t)ts.tv_nsec ^ ((uint64_t)ts.tv_sec << 20) ^
            (uint64_t)(uintptr_t)&s;
    }
    /* splitmix64 */
    uint64_t z = (s += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

/* Create the temporary file for target (its folder, a name that fits NAME_MAX),
 * with the given mode (the umask applies), each name tried armed in the signal
 * slot.  The name in *tmp.  fd or -1. */
static int make_temp(const char *target, mode_t mode, int slot, char **tmp)
{
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    size_t d = dir_len(target);
    const char *base = target + d;
    /* ".NAME.XXXXXX" names the target it belongs to; a long NAME gets the short form */
    bool named = strlen(base) + 8 <= NAME_MAX;
    size_t cap = d + (named ? strlen(base) : 6) + 9;
    char *t = malloc(cap);
    if (!t) {
        errno = ENOMEM;
        return -1;
    }
    memcpy(t, target, d);
    for (int tries = 0; tries < 100; tries++) {
        uint64_t r = rnd_next();
        char x[7];
        for (int k = 0; k < 6; k++, r /= 62)
            x[k] = digits[r % 62];
        x[6] = '\0';
        if (named)
            snprintf(t + d, cap - d, ".%s.%s", base, x);
        else
            snprintf(t + d, cap - d, ".rollab-%s", x);
        live_arm(slot, t);
        int fd = open(t, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, mode);
        if (fd >= 0) {
            *tmp = t;
            return fd;
        }
        live_disarm(slot);
        if (errno != EEXIST)
            break;
    }
    int e = errno;
    free(t);
    errno = e;
    return -1;
}

/* --- opening ---------------------------------------------------------------------- */

static void release(struct outfile *of)
{
    free(of->path);
    free(of->tmp);
    memset(of, 0, sizeof *of);
    of->live = -1;
}

static int fail(struct outfile *of, int e)
{
    release(of);
    errno = e;
    return -1;
}

/* A device or FIFO: opened as it is, never created or truncated.  O_NONBLOCK so
 * that a FIFO without a reader is ENXIO at once instead of a wait for ever; the
 * writes themselves block as usual. */
static int open_direct(struct outfile *of)
{
    int fd = open(of->path, O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return fail(of, errno);
    int fl = fcntl(fd, F_GETFL);
    if (fl < 0 || fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) != 0 || !(of->fp = fdopen(fd, "wb"))) {
        int e = errno;
        close(fd);
        return fail(of, e);
    }
    of->kind = OUTFILE_DIRECT;
    return 0;
}

static int open_atomic(struct outfile *of, const struct stat *old)
{
    of->live = live_take();
    int fd = make_temp(of->path, old ? 0600 : 0666, of->live, &of->tmp);
    if (fd < 0) {
        int e = errno;
        live_release(of->live);
        return fail(of, e);
    }
    if (old) {
        /* the new file takes the old one's place: its owner (root can give it) and
         * its permissions; set-id bits are not carried over to new contents */
        if (geteuid() == 0 && (old->st_uid != geteuid() || old->st_gid != getegid()))
            (void)!fchown(fd, old->st_uid, old->st_gid);
        fchmod(fd, old->st_mode & 0777);
    }
    of->fp = fdopen(fd, "wb");
    if (!of->fp) {
        int e = errno;
        close(fd);
        unlink(of->tmp);
        live_release(of->live);
        return fail(of, e);
    }
    of->kind = OUTFILE_ATOMIC;
    return 0;
}

int outfile_open(struct outfile *of, const char *path)
{
    memset(of, 0, sizeof *of);
    of->live = -1;
    if (!path) {
        errno = EINVAL;
        return -1;
    }
    if (outfile_is_stdout(path)) {
        of->path = strdup(path);
        if (!of->path)
            return fail(of, ENOMEM);
        of->fp = stdout;
        of->kind = OUTFILE_STDOUT;
        return 0;
    }
    int fd;
    of->path = resolve(path, &fd);
    if (!of->path)
        return fail(of, errno);
    if (fd == STDOUT_FILENO) {
        of->fp = stdout; /* the same stream as the program's other output, in order */
        of->kind = OUTFILE_STDOUT;
        return 0;
    }
    if (fd >= 0) {
        int d = fcntl(fd, F_DUPFD_CLOEXEC, 3);
        if (d < 0 || !(of->fp = fdopen(d, "wb"))) {
            int e = errno;
            if (d >= 0)
                close(d);
            return fail(of, e);
        }
        of->kind = OUTFILE_DIRECT;
        return 0;
    }
    struct stat st;
    if (stat(of->path, &st) == 0) {
        if (S_ISDIR(st.st_mode))
            return fail(of, EISDIR);
        if (!S_ISREG(st.st_mode))
            return open_direct(of);
        return open_atomic(of, &st);
    }
    if (errno != ENOENT)
        return fail(of, errno);
    return open_atomic(of, NULL);
}

/* --- committing later ---------------------------------------------------------------- */

/* A file written and closed, its write-back under way, its rename to come. */
struct deferred {
    int fd; /* kept open for the fsync */
    char *tmp, *path;
    int live;
    long tag;
};
static struct deferred deferred[MAX_DEFERRED];
static int ndeferred;
static bool deferring;
static long defer_tag;

/* The deferred files are made durable as they come by a thread of their own, so
 * that the wait for the disk overlaps the next figure instead of adding to the
 * end: the first `synced` of them are, and sync_err is the errno of the first
 * that failed (none after it is tried).  Under sync_lock: ndeferred, synced,
 * sync_err, closing. */
static pthread_mutex_t sync_lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t sync_more = PTHREAD_COND_INITIALIZER;
static pthread_t syncer;
static bool syncer_running, closing;
static int synced, sync_err;

static void *sync_deferred(void *arg)
{
    (void)arg;
    pthread_mutex_lock(&sync_lock);
    for (;;) {
        if (!sync_err && synced < ndeferred) {
            int fd = deferred[synced].fd;
            pthread_mutex_unlock(&sync_lock);
            int r = fsync(fd), e = errno;
            pthread_mutex_lock(&sync_lock);
            if (r == 0)
                synced++;
            else
                sync_err = e ? e : EIO;
        } else if (closing) {
            break;
        } else {
            pthread_cond_wait(&sync_more, &sync_lock);
        }
    }
    pthread_mutex_unlock(&sync_lock);
    return NULL;
}

/* The thread started with every signal blocked: they stay the main thread's, whose
 * handlers remove the temporary files.  Without it the files are synced at the end. */
static void start_syncer(void)
{
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_SETMASK, &all, &old);
    syncer_running = pthread_create(&syncer, NULL, sync_deferred, NULL) == 0;
    pthread_sigmask(SIG_SETMASK, &old, NULL);
}

void outfile_defer_begin(void)
{
    deferring = true;
    defer_tag = 0;
    synced = sync_err = 0;
    closing = false;
}

void outfile_defer_tag(long tag)
{
    defer_tag = tag;
}

/* Commit an atomic file later: flushed and closed now, the kernel told to start
 * writing it back; false (nothing done) when it cannot be deferred. */
static bool defer(struct outfile *of, bool *bad, int *e)
{
    if (!deferring || ndeferred >= MAX_DEFERRED || of->kind != OUTFILE_ATOMIC)
        return false;
    int fd = fcntl(fileno(of->fp), F_DUPFD_CLOEXEC, 3);
    if (fd < 0)
        return false;
    *bad = ferror(of->fp) || fflush(of->fp) != 0;
    if (!*bad)
        sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
    if (fclose(of->fp) != 0 && !*bad)
        *bad = true;
    *e = errno;
    of->fp = NULL;
    if (*bad) {
        close(fd);
        return true;
    }
    pthread_mutex_lock(&sync_lock);
    deferred[ndeferred++] = (struct deferred){fd, of->tmp, of->path, of->live, defer_tag};
    pthread_cond_signal(&sync_more);
    pthread_mutex_unlock(&sync_lock);
    if (!syncer_running)
        start_syncer();
    of->tmp = of->path = NULL;
    release(of);
    return true;
}

/* The folder of path synced: a rename in it made durable. */
static void sync_folder(const char *path)
{
    char *dir = dir_of(path);
    if (!dir)
        return;
    int dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        fsync(dfd);
        close(dfd);
    }
    free(dir);
}

/* The renames of the first n deferred files made durable, each folder once. */
static void sync_folders(int n)
{
    for (int i = 0; i < n; i++) {
        bool seen = false;
        for (int k = 0; k < i && !seen; k++)
            seen = dir_len(deferred[k].path) == dir_len(deferred[i].path) &&
                   memcmp(deferred[k].path, deferred[i].path, dir_len(deferred[i].path)) == 0;
        if (!seen)
            sync_folder(deferred[i].path);
    }
}

/* An atomic file that failed: its temporary file removed, errno e (EIO when 0). */
static int discard(struct outfile *of, int e)
{
    unlink(of->tmp);
    live_release(of->live);
    release(of);
    errno = e ? e : EIO;
    return -1;
}

int outfile_defer_end(outfile_lost_fn lost, void *ctx)
{
    int n = ndeferred, ok = 0, e = 0;
    deferring = false;
    if (syncer_running) {
        pthread_mutex_lock(&sync_lock);
        closing = true;
        pthread_cond_signal(&sync_more);
        pthread_mutex_unlock(&sync_lock);
        pthread_join(syncer, NULL);
        syncer_running = false;
        ok = synced;
        e = sync_err;
    }
    /* every file durable before any is renamed (those the thread did not reach, or
     * all when it could not be started) */
    while (!e && ok < n && fsync(deferred[ok].fd) == 0)
        ok++;
    if (ok < n && !e)
        e = errno;
    for (int i = 0; i < n; i++) {
        struct deferred *d = &deferred[i];
        close(d->fd);
        if (i < ok && rename(d->tmp, d->path) != 0) {
            e = errno;
            ok = i;
        }
        if (i >= ok) {
            unlink(d->tmp);
            if (lost)
                lost(d->tag, d->path, i == ok ? (e ? e : EIO) : 0, ctx);
        }
        live_release(d->live);
    }
    sync_folders(ok);
    for (int i = 0; i < n; i++) {
        free(deferred[i].tmp);
        free(deferred[i].path);
    }
    ndeferred = 0;
    errno = e;
    return ok < n ? -1 : 0;
}

/* --- finishing --------------------------------------------------------------------- */

int outfile_commit(struct outfile *of)
{
    if (!of->fp) {
        errno = EINVAL;
        return -1;
    }
    if (of->kind == OUTFILE_STDOUT) {
        bool bad = ferror(of->fp) || fflush(of->fp) != 0;
        int e = errno;
        release(of);
        if (bad) {
            errno = e ? e : EIO;
            return -1;
        }
        return 0;
    }
    int e = 0;
    bool bad = false;
    if (defer(of, &bad, &e))
        return bad ? discard(of, e) : 0;
    bad = ferror(of->fp) || fflush(of->fp) != 0 ||
          (of->kind == OUTFILE_ATOMIC && fsync(fileno(of->fp)) != 0);
    if (bad)
        e = errno;
    if (fclose(of->fp) != 0 && !bad) {
        bad = true;
        e = errno;
    }
    of->fp = NULL;
    if (of->kind == OUTFILE_DIRECT) {
        release(of);
        if (bad) {
            errno = e ? e : EIO;
            return -1;
        }
        return 0;
    }
    if (!bad && rename(of->tmp, of->path) != 0) {
        bad = true;
        e = errno;
    }
    if (bad)
        return discard(of, e);
    live_release(of->live);
    sync_folder(of->path); /* make the rename itself durable */
    release(of);
    return 0;
}

void outfile_abort(struct outfile *of)
{
    int e = errno;
    if (of->kind == OUTFILE_STDOUT) {
        fflush(of->fp);
    } else {
        if (of->fp)
            fclose(of->fp);
        if (of->tmp) {
            unlink(of->tmp);
            live_release(of->live);
        }
    }
    release(of);
    errno = e;
}

int outfile_write(const char *path, const void *data, size_t len)
{
    struct outfile of;
    if (outfile_open(&of, path))
        return -1;
    if (len && fwrite(data, 1, len, of.fp) != len) {
        int e = errno;
        outfile_abort(&of);
        errno = e ? e : EIO;
        return -1;
    }
    return outfile_commit(&of);
}

/* --- questions before writing -------------------------------------------------------- */

int outfile_check(const char *path)
{
    if (!path) {
        errno = EINVAL;
        return -1;
    }
    if (outfile_is_stdout(path))
        return 0;
    int fd;
    char *p = resolve(path, &fd);
    if (!p)
        return -1;
    /* a descriptor of ours (as /dev/stdout is): the write itself will tell */
    int rc = 0;
    struct stat st;
    bool there = fd < 0 && stat(p, &st) == 0;
    if (there && S_ISDIR(st.st_mode)) {
        errno = EISDIR;
        rc = -1;
    } else if (there && !S_ISREG(st.st_mode)) {
        rc = access(p, W_OK);
    } else if (fd < 0) {
        /* a new file or a replaced one: made in its folder */
        char *dir = dir_of(p);
        struct stat ds;
        if (!dir) {
            errno = ENOMEM;
            rc = -1;
        } else if (stat(dir, &ds) != 0) {
            rc = -1;
        } else if (!S_ISDIR(ds.st_mode)) {
            errno = ENOTDIR;
            rc = -1;
        } else {
            rc = access(dir, W_OK | X_OK);
        }
        free(dir);
    }
    int e = errno;
    free(p);
    errno = e;
    return rc;
}

/* A name not there yet in a canonical spelling: symlinks followed, the folder made
 * absolute by realpath.  When the folder does not exist either, the name as is. */
static char *canonical(const char *path)
{
    int fd;
    char *p = resolve(path, &fd);
    if (!p)
        return NULL;
    size_t d = dir_len(p);
    char *dir = d ? strndup(p, d) : strdup(".");
    char *real = dir ? realpath(dir, NULL) : NULL;
    free(dir);
    if (!real)
        return p;
    const char *base = p + d;
    size_t n = strlen(real) + strlen(base) + 2;
    char *out = malloc(n);
    if (out)
        snprintf(out, n, "%s/%s", strcmp(real, "/") == 0 ? "" : real, base);
    free(real);
    free(p);
    return out;
}

bool outfile_same_file(const char *a, const char *b)
{
    if (!a || !b || outfile_is_stdout(a) || outfile_is_stdout(b))
        return false;
    struct stat sa, sb;
    bool ea = stat(a, &sa) == 0, eb = stat(b, &sb) == 0;
    if (ea && eb)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino && !S_ISCHR(sa.st_mode);
    if (ea || eb)
        return false;
    char *ca = canonical(a), *cb = canonical(b);
    bool same = ca && cb && strcmp(ca, cb) == 0;
    free(ca);
    free(cb);
    return same;
}

const char *outfile_strerror(int err)
{
    if (err == ENXIO)
        return "no process is reading it (or no such device)";
    return strerror(err);
}
