/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* batch.h - independent jobs (the figures of `rollab figures`) run by worker
 * processes, so that the cores of the machine draw at once.
 *
 * The jobs are handed out largest first (by the weights given, e.g. pixels), each
 * to the next worker that is free, so the work evens out whatever a job turns out
 * to cost.  With as many cores as workers, each worker keeps to a core of its own.
 * Each worker is a fork() of the caller: it sees the
 * caller's memory as it was (the scenes built before), and its output files are
 * written atomically as everywhere (figures/outfile.h), all put in place together
 * once the worker has done its share: one wait for the disk per worker, not two per
 * file.  A file that cannot be put in place then fails its job.  What a job says on stderr
 * is passed to the caller, which prints the message of the first job that failed
 * only, so a failure is one line as with one process; no job is taken after it, and
 * the jobs under way end and have their files put in place (status 0 is a file that
 * is there).  A worker that dies has its jobs counted as not run.
 * A signal that ends the caller (SIGTERM, SIGHUP, SIGINT) is passed on to the
 * workers first, which remove their temporary files.
 *
 * With one job or one worker everything runs in the calling process, in order,
 * stopping at the first failure.  Workers are forked before any job runs, so no
 * library thread started by a job (fontconfig's) exists at a fork.
 */
#ifndef ROLLAB_BATCH_H
#define ROLLAB_BATCH_H

#include <stddef.h>

/* Run job i; returns its exit status (0 done).  Messages go to stderr. */
typedef int (*batch_job_fn)(size_t i, void *ctx);
/* Called in the calling process as each job ends, in the order they end. */
typedef void (*batch_done_fn)(size_t i, int status, void *ctx);

/* Run jobs 0..n-1 with at most `workers` processes.  weight[i] > 0 orders and
 * balances them (NULL: all equal).  status[i] gets each job's exit status, -1 for
 * a job that did not run.  Returns 0 when every job succeeded, else the status of
 * the first one that failed (3 when a worker itself died). */
int batch_run(size_t n, const double *weight, int workers, batch_job_fn job, batch_done_fn done,
              void *ctx, int *status);

/* The number of cores online (at least 1): the default number of workers. */
int batch_cores(void);

#endif
