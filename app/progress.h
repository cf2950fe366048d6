/* progress.h - what the learner has done: steps seen and questions answered,
 * per lesson, kept in $XDG_STATE_HOME/rollab/progress (default
 * ~/.local/state/rollab/progress).
 *
 * The file is text, one line per lesson after a header:
 *     rollab-progress 1
 *     yaw-pitch-roll seen=3f answered=14 right=10
 * with one bit per step (hexadecimal, step 1 = bit 0).  It is always written
 * atomically (figures/outfile.h).  A file that does not read back exactly is
 * "corrupt": the caller reports it once and the next save replaces it.
 * No curses here.
 */
#ifndef ROLLAB_PROGRESS_H
#define ROLLAB_PROGRESS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct progress_entry {
    char name[64];     /* the lesson's name */
    uint64_t seen;     /* bit k: step k+1 was shown */
    uint64_t answered; /* bit k: the question of step k+1 was answered (or revealed) */
    uint64_t right;    /* bit k: ... and answered right */
};

struct progress {
    struct progress_entry *e;
    size_t n;
    char path[4096];   /* where it is saved ("" when no home is known) */
};

enum progress_load {
    PROGRESS_OK = 0,
    PROGRESS_MISSING,  /* no file yet: empty progress */
    PROGRESS_CORRUPT,  /* unreadable content: empty progress, replace on save */
    PROGRESS_NO_PATH   /* neither XDG_STATE_HOME nor HOME: progress is not kept */
};

/* The progress file's path from the environment, into buf.  Returns false when
 * neither XDG_STATE_HOME (absolute) nor HOME is set. */
bool progress_default_path(char *buf, size_t size);
/* Load from path (NULL: the default).  Always leaves a usable *p. */
enum progress_load progress_load(struct progress *p, const char *path);
/* Write atomically, creating the folders.  Returns 0, or -1 with errno. */
int progress_save(const struct progress *p);
void progress_free(struct progress *p);
/* The entry of a lesson, created when missing (NULL only when out of memory). */
struct progress_entry *progress_get(struct progress *p, const char *name);
/* Number of set bits among the first n. */
int progress_count(uint64_t bits, size_t n);

#endif
