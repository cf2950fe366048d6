/* render_loader.c - the page backend (figures/render_cairo.c) as a module that
 * is loaded only when something is drawn.
 *
 * cairo and pango bring some forty shared libraries whose start-up costs more
 * than the rest of rollab together (about 8 ms against 2 ms), and most runs —
 * `rollab calc ...`, the lessons, `--version` — never draw a page.  So the
 * binary does not link them: the functions of render_cairo.h are defined here,
 * and each forwards to the same function in rollab-cairo.so, which is opened
 * with dlopen the first time one of them is called.
 *
 * The module is looked for, in order: $ROLLAB_RENDERER (a full path); beside the
 * executable (the build tree); ../lib/rollab/ from the executable (an installed
 * tree moved elsewhere); and ROLLAB_LIBDIR, where `make install` puts it.  When
 * none loads, rollab says so in one line and exits with status 3.
 */
#include "render_cairo.h"

#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

#ifndef ROLLAB_LIBDIR
#define ROLLAB_LIBDIR "/usr/local/lib/rollab"
#endif

#define MODULE "rollab-cairo.so"

struct backend {
    int (*format_from_name)(const char *);
    int (*format_from_path)(const char *);
    const char *(*format_name)(enum render_format);
    void (*meta_for)(const struct fig_def *, struct fig_meta *, char *, size_t);
    const char *(*font_resolve)(const char *);
    enum rb_status (*to_file_opts)(const struct scene *, const struct fig_meta *, const char *,
                                   enum render_format, double, const struct render_opts *);
    void (*png_size)(const struct scene *, double, int *, int *);
};

static void *try_open(const char *path, char *why, size_t size)
{
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h && !why[0])
        snprintf(why, size, "%s", dlerror());
    return h;
}

static void *open_module(void)
{
    char why[512] = "", path[PATH_MAX + 64], exe[PATH_MAX];
    const char *env = getenv("ROLLAB_RENDERER");
    void *h = NULL;
    if (env && *env)
        h = try_open(env, why, sizeof why);
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (!h && n > 0) {
        exe[n] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash) {
            *slash = '\0';
            snprintf(path, sizeof path, "%s/%s", exe, MODULE);
            if (!(h = try_open(path, why, sizeof why))) {
                snprintf(path, sizeof path, "%s/../lib/rollab/%s", exe, MODULE);
                h = try_open(path, why, sizeof why);
            }
        }
    }
    if (!h)
        h = try_open(ROLLAB_LIBDIR "/" MODULE, why, sizeof why);
    if (!h) {
        fprintf(stderr, "rollab: cannot load the figure renderer %s (%s)\n", MODULE, why);
        exit(EXIT_IO);
    }
    return h;
}

/* A symbol of the module, or a one-line message and exit status 3. */
static void *need(void *h, const char *name)
{
    void *sym = dlsym(h, name);
    if (!sym) {
        fprintf(stderr, "rollab: the figure renderer %s lacks %s\n", MODULE, name);
        exit(EXIT_IO);
    }
    return sym;
}

/* POSIX dlsym hands functions over as object pointers; copying the bytes into
 * the function pointer is the portable way to convert them. */
static void set_fn(void *field, size_t size, void *sym)
{
    memcpy(field, &sym, size);
}

static const struct backend *backend(void)
{
    static struct backend b;
    static int loaded;
    if (loaded)
        return &b;
    void *h = open_module();
    set_fn(&b.format_from_name, sizeof b.format_from_name, need(h, "render_format_from_name"));
    set_fn(&b.format_from_path, sizeof b.format_from_path, need(h, "render_format_from_path"));
    set_fn(&b.format_name, sizeof b.format_name, need(h, "render_format_name"));
    set_fn(&b.meta_for, sizeof b.meta_for, need(h, "render_meta_for"));
    set_fn(&b.font_resolve, sizeof b.font_resolve, need(h, "render_font_resolve"));
    set_fn(&b.to_file_opts, sizeof b.to_file_opts, need(h, "render_scene_to_file_opts"));
    set_fn(&b.png_size, sizeof b.png_size, need(h, "render_png_size"));
    loaded = 1;
    return &b;
}

int render_format_from_name(const char *name)
{
    return backend()->format_from_name(name);
}

int render_format_from_path(const char *path)
{
    return backend()->format_from_path(path);
}

const char *render_format_name(enum render_format f)
{
    return backend()->format_name(f);
}

void render_meta_for(const struct fig_def *def, struct fig_meta *out, char *source_buf,
                     size_t source_size)
{
    backend()->meta_for(def, out, source_buf, source_size);
}

const char *render_font_resolve(const char *wanted)
{
    return backend()->font_resolve(wanted);
}

enum rb_status render_scene_to_file_opts(const struct scene *sc, const struct fig_meta *meta,
                                         const char *path, enum render_format format,
                                         double dpi, const struct render_opts *opts)
{
    return backend()->to_file_opts(sc, meta, path, format, dpi, opts);
}

enum rb_status render_scene_to_file(const struct scene *sc, const struct fig_meta *meta,
                                    const char *path, enum render_format format, double dpi)
{
    return backend()->to_file_opts(sc, meta, path, format, dpi, NULL);
}

void render_png_size(const struct scene *sc, double dpi, int *width, int *height)
{
    backend()->png_size(sc, dpi, width, height);
}
