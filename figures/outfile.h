/* outfile.h - files written atomically: a temporary file in the same folder,
 * fsync, then rename over the target.  A reader (or a kill -9) never sees a
 * half-written file: the target is the old file or the new one.
 *
 *   struct outfile of;
 *   if (outfile_open(&of, "fig.png")) ...error: errno says why...
 *   fwrite(..., of.fp); ...
 *   if (outfile_commit(&of)) ...error...   // or outfile_abort(&of)
 */
#ifndef ROLLAB_OUTFILE_H
#define ROLLAB_OUTFILE_H

#include <stddef.h>
#include <stdio.h>

struct outfile {
    FILE *fp;          /* write here */
    char *path;        /* the target */
    char *tmp;         /* the temporary file beside it */
};

/* Create the temporary file beside path.  Returns 0, or -1 with errno set. */
int outfile_open(struct outfile *of, const char *path);
/* Flush, fsync, close and rename onto the target; on any failure the temporary
 * file is removed and the target left as it was.  Returns 0 or -1 (errno). */
int outfile_commit(struct outfile *of);
/* Close and remove the temporary file; the target is untouched. */
void outfile_abort(struct outfile *of);
/* The whole cycle for a buffer in memory. */
int outfile_write(const char *path, const void *data, size_t len);

#endif
