#include "outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int outfile_open(struct outfile *of, const char *path)
{
    memset(of, 0, sizeof *of);
    size_t n = strlen(path);
    of->path = strdup(path);
    of->tmp = malloc(n + 16);
    if (!of->path || !of->tmp) {
        free(of->path);
        free(of->tmp);
        errno = ENOMEM;
        return -1;
    }
    /* ".NAME.XXXXXX" beside the target, so rename() stays on one filesystem. */
    const char *slash = strrchr(path, '/');
    size_t dir = slash ? (size_t)(slash - path + 1) : 0;
    memcpy(of->tmp, path, dir);
    snprintf(of->tmp + dir, n + 16 - dir, ".%s.XXXXXX", path + dir);
    int fd = mkstemp(of->tmp);
    if (fd < 0) {
        int e = errno;
        free(of->path);
        free(of->tmp);
        memset(of, 0, sizeof *of);
        errno = e;
        return -1;
    }
    fchmod(fd, 0644);
    of->fp = fdopen(fd, "wb");
    if (!of->fp) {
        int e = errno;
        close(fd);
        unlink(of->tmp);
        free(of->path);
        free(of->tmp);
        memset(of, 0, sizeof *of);
        errno = e;
        return -1;
    }
    return 0;
}

static void release(struct outfile *of)
{
    free(of->path);
    free(of->tmp);
    memset(of, 0, sizeof *of);
}

int outfile_commit(struct outfile *of)
{
    if (!of->fp) {
        errno = EINVAL;
        return -1;
    }
    int bad = ferror(of->fp) || fflush(of->fp) != 0 || fsync(fileno(of->fp)) != 0;
    int e = errno;
    if (fclose(of->fp) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    of->fp = NULL;
    if (!bad && rename(of->tmp, of->path) != 0) {
        bad = 1;
        e = errno;
    }
    if (bad) {
        unlink(of->tmp);
        release(of);
        errno = e ? e : EIO;
        return -1;
    }
    /* make the rename itself durable */
    const char *slash = strrchr(of->path, '/');
    char *dir = slash ? strndup(of->path, (size_t)(slash - of->path) + 1) : strdup(".");
    if (dir) {
        int dfd = open(dir, O_RDONLY | O_DIRECTORY);
        if (dfd >= 0) {
            fsync(dfd);
            close(dfd);
        }
        free(dir);
    }
    release(of);
    return 0;
}

void outfile_abort(struct outfile *of)
{
    if (of->fp)
        fclose(of->fp);
    if (of->tmp)
        unlink(of->tmp);
    release(of);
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
