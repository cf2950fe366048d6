#include "progress.h"

#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "outfile.h"

bool progress_default_path(char *buf, size_t size)
{
    const char *xdg = getenv("XDG_STATE_HOME"), *home = getenv("HOME");
    int n;
    if (xdg && xdg[0] == '/') /* the XDG rule: relative paths are ignored */
        n = snprintf(buf, size, "%s/rollab/progress", xdg);
    else if (home && *home)
        n = snprintf(buf, size, "%s/.local/state/rollab/progress", home);
    else
        return false;
    return n > 0 && (size_t)n < size;
}

void progress_free(struct progress *p)
{
    free(p->e);
    p->e = NULL;
    p->n = 0;
}

struct progress_entry *progress_get(struct progress *p, const char *name)
{
    for (size_t i = 0; i < p->n; i++)
        if (strcmp(p->e[i].name, name) == 0)
            return &p->e[i];
    struct progress_entry *e = realloc(p->e, (p->n + 1) * sizeof *e);
    if (!e)
        return NULL;
    p->e = e;
    e = &p->e[p->n++];
    memset(e, 0, sizeof *e);
    snprintf(e->name, sizeof e->name, "%s", name);
    return e;
}

int progress_count(uint64_t bits, size_t n)
{
    int c = 0;
    for (size_t i = 0; i < n && i < 64; i++)
        c += (int)((bits >> i) & 1u);
    return c;
}

static bool parse_bits(const char *field, const char *key, uint64_t *out)
{
    size_t k = strlen(key);
    if (strncmp(field, key, k) != 0 || field[k] != '=' || !field[k + 1])
        return false;
    char *end;
    errno = 0;
    unsigned long long v = strtoull(field + k + 1, &end, 16);
    if (*end || errno || field[k + 1] == '-')
        return false;
    *out = (uint64_t)v;
    return true;
}

static bool parse_line(char *line, struct progress_entry *e)
{
    char *f[4];
    int n = 0;
    for (char *t = strtok(line, " "); t && n < 5; t = strtok(NULL, " "))
        if (n < 4)
            f[n++] = t;
        else
            return false;
    if (n != 4 || strlen(f[0]) >= sizeof e->name)
        return false;
    memset(e, 0, sizeof *e);
    snprintf(e->name, sizeof e->name, "%s", f[0]);
    return parse_bits(f[1], "seen", &e->seen) && parse_bits(f[2], "answered", &e->answered) &&
           parse_bits(f[3], "right", &e->right) && (e->right & ~e->answered) == 0;
}

enum progress_load progress_load(struct progress *p, const char *path)
{
    memset(p, 0, sizeof *p);
    if (path)
        snprintf(p->path, sizeof p->path, "%s", path);
    else if (!progress_default_path(p->path, sizeof p->path))
        return PROGRESS_NO_PATH;
    FILE *f = fopen(p->path, "r");
    if (!f)
        return PROGRESS_MISSING;
    char line[512];
    bool ok = fgets(line, sizeof line, f) && strcmp(line, "rollab-progress 1\n") == 0;
    while (ok && fgets(line, sizeof line, f)) {
        size_t n = strlen(line);
        if (n == 0 || line[n - 1] != '\n') {
            ok = false;
            break;
        }
        line[n - 1] = '\0';
        struct progress_entry e;
        if (!parse_line(line, &e)) {
            ok = false;
            break;
        }
        struct progress_entry *slot = progress_get(p, e.name);
        if (!slot) {
            ok = false;
            break;
        }
        *slot = e;
    }
    if (ferror(f))
        ok = false;
    fclose(f);
    if (!ok) {
        progress_free(p);
        return PROGRESS_CORRUPT;
    }
    return PROGRESS_OK;
}

/* mkdir -p for the folders of path. */
static int make_dirs(const char *path)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *s = buf + 1; *s; s++) {
        if (*s != '/')
            continue;
        *s = '\0';
        if (mkdir(buf, 0700) != 0 && errno != EEXIST)
            return -1;
        *s = '/';
    }
    return 0;
}

int progress_save(const struct progress *p)
{
    if (!p->path[0]) {
        errno = ENOENT;
        return -1;
    }
    size_t cap = 32 + p->n * 128, len = 0;
    char *buf = malloc(cap);
    if (!buf)
        return -1;
    len += (size_t)snprintf(buf, cap, "rollab-progress 1\n");
    for (size_t i = 0; i < p->n; i++)
        len += (size_t)snprintf(buf + len, cap - len, "%s seen=%" PRIx64 " answered=%" PRIx64
                                " right=%" PRIx64 "\n", p->e[i].name, p->e[i].seen,
                                p->e[i].answered, p->e[i].right);
    int rc = make_dirs(p->path);
    if (rc == 0)
        rc = outfile_write(p->path, buf, len);
    int e = errno;
    free(buf);
    errno = e;
    return rc;
}
