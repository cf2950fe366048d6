/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* test_handout.c - `rollab lessons --print`, read back from what it writes:
 * pdfinfo's page sizes and counts (A4, Letter), pdftotext's text (every step's
 * title, every question, the appendix's answers read from the lesson files or,
 * for the exercise on Fig. 9.10, from the book's ratios), the words' boxes inside
 * the page's margins, a page number at the foot of each page, the Markdown's
 * figures as PNG files beside it, and the refusals (bad lesson, paper, name or
 * folder: one line, exit 2, nothing written). */
#define _GNU_SOURCE /* memmem */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <dirent.h>
#include <cmocka.h>

#include "assert_near.h"
#include "exercise.h"
#include "fixtures.h"
#include "handout.h"
#include "harness.h"
#include "lesson.h"
#include "render_cairo.h"
#include "render_doc.h"
#include "sheet.h"
#include "scene.h"

#define PT_PER_MM (72.0 / 25.4)

static const char *in_tmp(const char *name)
{
    static char buf[8][600];
    static int k;
    k = (k + 1) % 8;
    snprintf(buf[k], sizeof buf[k], "%s/%s", test_tmp, name);
    return buf[k];
}

/* The output of a shell command (poppler's tools), malloc'ed. */
static char *shell(const char *fmt, ...)
{
    char cmd[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    size_t cap = 1 << 16, len = 0, n;
    char *buf = malloc(cap);
    assert_non_null(buf);
    while ((n = fread(buf + len, 1, cap - 1 - len, p)) > 0) {
        len += n;
        if (len + 1 == cap) {
            cap *= 2;
            buf = realloc(buf, cap);
            assert_non_null(buf);
        }
    }
    buf[len] = '\0';
    pclose(p);
    return buf;
}

static void ok(struct run_result *r)
{
    if (r->status != 0)
        fprintf(stderr, "rollab said: %s\n", r->err);
    assert_int_equal(r->status, 0);
    assert_string_equal(r->err, "");
    run_free(r);
}

static void pdf_size(const char *pdf, int *pages, double *w, double *h)
{
    char *out = shell("pdfinfo '%s'", pdf);
    const char *p = strstr(out, "Pages:");
    assert_non_null(p);
    *pages = atoi(p + 6);
    p = strstr(out, "Page size:");
    assert_non_null(p);
    assert_int_equal(sscanf(p + 10, "%lf x %lf", w, h), 2);
    free(out);
}

/* --- text compared without spaces, scripts or ligatures -------------------------- */

/* s as comparable bytes: no white space, no emphasis bytes, Unicode sub- and
 * superscripts as their ASCII characters, the minus sign and the ligatures
 * written out.  pdftotext's spacing around a subscript or at a line break then
 * does not matter. */
static char *squeeze(const char *s)
{
    static const char *const lig[][2] = {{"\xef\xac\x80", "ff"},
                                         {"\xef\xac\x81", "fi"},
                                         {"\xef\xac\x82", "fl"},
                                         {"\xef\xac\x83", "ffi"},
                                         {"\xef\xac\x84", "ffl"},
                                         {"\xe2\x88\x92", "-"},
                                         /* a Greek letter's dots as the PDF sets them:
                                          * the spacing mark (and a zero-width space) */
                                         {"\xcb\x99", "\xcc\x87"},
                                         {"\xc2\xa8", "\xcc\x88"},
                                         {"\xe2\x80\x8b", ""}};
    char *out = malloc(strlen(s) * 3 + 1);
    assert_non_null(out);
    size_t n = 0;
    for (const char *p = s; *p;) {
        if (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\f' || *p == LESSON_EMPH_ON ||
            *p == LESSON_EMPH_OFF) {
            p++;
            continue;
        }
        bool done = false;
        for (size_t k = 0; k < sizeof lig / sizeof lig[0] && !done; k++)
            if (strncmp(p, lig[k][0], strlen(lig[k][0])) == 0) {
                memcpy(out + n, lig[k][1], strlen(lig[k][1]));
                n += strlen(lig[k][1]);
                p += strlen(lig[k][0]);
                done = true;
            }
        for (int sup = 0; sup < 2 && !done && (unsigned char)*p >= 0x80; sup++)
            for (char c = 0x21; c < 0x7f && !done; c++) {
                const char *u = scene_script_char(c, sup);
                if (u && strncmp(p, u, strlen(u)) == 0) {
                    out[n++] = c;
                    p += strlen(u);
                    done = true;
                }
            }
        if (!done)
            out[n++] = *p++;
    }
    out[n] = '\0';
    return out;
}

/* Light markup as the handout prints it, squeezed; at most max bytes (0: all),
 * cut at a character's start. */
static char *expect_text(const char *light, size_t max)
{
    char buf[8192];
    lesson_markup(light, true, buf, sizeof buf);
    char *s = squeeze(buf);
    if (max && strlen(s) > max) {
        size_t k = max;
        while (k > 0 && ((unsigned char)s[k] & 0xC0) == 0x80)
            k--;
        s[k] = '\0';
    }
    return s;
}

static void assert_contains(const char *hay, const char *needle, const char *what)
{
    if (!strstr(hay, needle))
        fprintf(stderr, "not in the handout's text (%s): '%s'\n", what, needle);
    assert_non_null(strstr(hay, needle));
}

/* The answer the appendix must give, squeezed, from the lesson file; NULL for an
 * exercise (check_exercise). */
static char *expect_answer(const struct lesson_step *st)
{
    const struct lesson_question *q = &st->question;
    char buf[512];
    if (q->kind == LESSON_Q_NUMBER) {
        snprintf(buf, sizeof buf, "Answer:%g", q->answer);
    } else if (q->kind == LESSON_Q_CHOICE) {
        char c[400];
        lesson_markup(q->choices[q->correct], true, c, sizeof c);
        snprintf(buf, sizeof buf, "Answer:(%c)%s", 'a' + q->correct, c);
    } else {
        return NULL;
    }
    return squeeze(buf);
}

/* An exercise's answer in the appendix: on Fig. 9.10 at 6 degrees the book's
 * ratio, and -ratio times the roll for the camber (eq. 9.52); elsewhere a number. */
static void check_exercise(const char *text, const struct lesson *l, size_t k)
{
    const struct lesson_step *st = &l->steps[k];
    char where[64];
    snprintf(where, sizeof where, "(lesson%d,step%zu:", l->number, k + 1);
    const char *p = strstr(text, where);
    assert_non_null(p);
    p = strstr(p, "Answer:");
    assert_non_null(p);
    p = strchr(p, '=');
    assert_non_null(p);
    double v = strtod(p + 1, NULL);
    if (strcmp(st->scene->id, "9.10") != 0) {
        assert_true(isfinite(v) && v != 0);
        return;
    }
    double r = exercise_book_ratio[st->question.ex_case];
    if (st->question.ex_camber)
        assert_near(v, -r * 6.0, 0.05);
    else
        assert_near(v, r, 0.011);
}

/* Every step title, every question and its answer of lesson l are in text. */
static void check_lesson_text(const char *text, const struct lesson *l)
{
    char head[512];
    lesson_markup(l->title, true, head, sizeof head);
    char *h = squeeze(head);
    assert_contains(text, h, "the lesson's title");
    free(h);
    for (size_t k = 0; k < l->nsteps; k++) {
        const struct lesson_step *st = &l->steps[k];
        char *t = expect_text(st->title, 0);
        assert_contains(text, t, "a step's title");
        free(t);
        if (st->question.kind == LESSON_Q_NONE)
            continue;
        char *q = expect_text(st->question.prompt, 120);
        assert_contains(text, q, "a question");
        free(q);
        char *a = expect_answer(st);
        if (a)
            assert_contains(text, a, "an answer");
        else
            check_exercise(text, l, k);
        free(a);
        for (size_t c = 0; c < st->question.nchoices; c++) {
            char *o = expect_text(st->question.choices[c], 80);
            assert_contains(text, o, "an option");
            free(o);
        }
    }
}

static void load_builtin(struct lesson_set *set)
{
    char err[512];
    assert_int_equal(lesson_set_load(NULL, set, err, sizeof err), RB_OK);
}

/* No word's box beyond 15 mm of the page's edges (20 mm margins, some slack). */
static void check_margins(const char *pdf, double w, double h)
{
    char *out = shell("pdftotext -bbox '%s' -", pdf);
    int words = 0;
    for (const char *p = strstr(out, "<word "); p; p = strstr(p + 1, "<word ")) {
        double x0, y0, x1, y1;
        assert_int_equal(sscanf(p, "<word xMin=\"%lf\" yMin=\"%lf\" xMax=\"%lf\" yMax=\"%lf\"", &x0,
                                &y0, &x1, &y1),
                         4);
        if (x0 < 15 * PT_PER_MM || x1 > w - 15 * PT_PER_MM || y0 < 10 * PT_PER_MM ||
            y1 > h - 8 * PT_PER_MM)
            fprintf(stderr, "a word off the text block: %.80s\n", p);
        assert_true(x0 >= 15 * PT_PER_MM && x1 <= w - 15 * PT_PER_MM);
        assert_true(y0 >= 10 * PT_PER_MM && y1 <= h - 8 * PT_PER_MM);
        words++;
    }
    assert_true(words > 500);
    free(out);
}

/* Page k's last line of text ends with "k / pages" (after the footer's title). */
static void check_page_numbers(const char *pdf, int pages)
{
    for (int k = 1; k <= pages; k++) {
        char *out = shell("pdftotext -layout -f %d -l %d '%s' -", k, k, pdf);
        char *end = out + strlen(out);
        while (end > out && (end[-1] == '\n' || end[-1] == '\f' || end[-1] == ' '))
            *--end = '\0';
        char want[32];
        int n = snprintf(want, sizeof want, " %d / %d", k, pages);
        if (end - out < n || strcmp(end - n, want) != 0)
            fprintf(stderr, "page %d does not end with '%s': ...%s\n", k, want,
                    end - out > 40 ? end - 40 : out);
        assert_true(end - out >= n && strcmp(end - n, want) == 0);
        free(out);
    }
}

static void test_one_lesson_a4(void **state)
{
    (void)state;
    const char *pdf = in_tmp("yaw.pdf");
    struct run_result r;
    run_rollabv(&r, "lessons", "--print", "1", "-o", pdf, NULL);
    ok(&r);
    struct lesson_set set;
    load_builtin(&set);
    int pages;
    double w, h;
    pdf_size(pdf, &pages, &w, &h);
    assert_true(fabs(w - 595.3) < 1 && fabs(h - 841.9) < 1); /* A4: 210 x 297 mm */
    /* a step takes at most a page or so with its figure; the appendix one or two */
    assert_true(pages >= 3 && pages <= (int)set.lessons[0].nsteps + 3);
    char *raw = shell("pdftotext '%s' -", pdf);
    char *text = squeeze(raw);
    check_lesson_text(text, &set.lessons[0]);
    assert_contains(text, "Answersandexplanations", "the appendix");
    /* the readouts as tables: lesson 1 opens with the identity matrix */
    assert_contains(text, "Livenumbersatthesevalues(readoutmatrix)", "a readout's caption");
    assert_contains(text, "i3[1.0000.0000.000]", "the identity's first row");
    free(text);
    free(raw);
    check_margins(pdf, w, h);
    check_page_numbers(pdf, pages);
    /* the outline: the lesson, then each step by its number (cairo writes the
     * entries as plain PDF strings, uncompressed) */
    size_t len;
    char *bytes = read_file(pdf, &len);
    assert_non_null(bytes);
    assert_non_null(memmem(bytes, len, "/Title (Lesson 1. Yaw, pitch and roll)", 38));
    for (size_t k = 0; k < set.lessons[0].nsteps; k++) {
        char entry[32];
        int n = snprintf(entry, sizeof entry, "/Title (1.%zu  ", k + 1);
        assert_non_null(memmem(bytes, len, entry, (size_t)n));
    }
    free(bytes);
    lesson_set_free(&set);
}

/* The contents on page 1 give each lesson's page, and the lesson's title is there. */
static void check_contents(const char *pdf, const struct lesson_set *set, int pages)
{
    char *first = shell("pdftotext -layout -f 1 -l 1 '%s' -", pdf);
    assert_non_null(strstr(first, "Contents"));
    int last = 1;
    for (size_t i = 0; i < set->n; i++) {
        char head[64];
        snprintf(head, sizeof head, "Lesson %d. ", set->lessons[i].number);
        const char *line = strstr(first, head);
        assert_non_null(line);
        const char *eol = strchr(line, '\n');
        assert_non_null(eol);
        const char *num = eol;
        while (num > line && num[-1] >= '0' && num[-1] <= '9')
            num--;
        int page = atoi(num);
        assert_true(page > last && page <= pages); /* in order, after the contents */
        last = page;
        char *there = shell("pdftotext -f %d -l %d '%s' -", page, page, pdf);
        char *sq = squeeze(there);
        char title[512];
        lesson_markup(set->lessons[i].title, true, title, sizeof title);
        char *want = squeeze(title);
        assert_contains(sq, want, "a lesson's title on its page");
        free(want);
        free(sq);
        free(there);
    }
    free(first);
}

static void test_all_letter(void **state)
{
    (void)state;
    const char *pdf = in_tmp("all.pdf");
    struct run_result r;
    run_rollabv(&r, "lessons", "--print", "all", "--paper", "letter", "-o", pdf, NULL);
    ok(&r);
    struct lesson_set set;
    load_builtin(&set);
    int pages;
    double w, h;
    pdf_size(pdf, &pages, &w, &h);
    assert_true(fabs(w - 612) < 1 && fabs(h - 792) < 1); /* US Letter: 8.5 x 11 in */
    size_t steps = 0;
    for (size_t i = 0; i < set.n; i++)
        steps += set.lessons[i].nsteps;
    /* every lesson starts a page; two steps share a page at best */
    assert_true(pages >= (int)set.n + 1 && pages >= (int)steps / 2);
    assert_true(pages <= 2 * (int)steps); /* a full-size figure and its question: two */
    char *raw = shell("pdftotext '%s' -", pdf);
    char *text = squeeze(raw);
    for (size_t i = 0; i < set.n; i++)
        check_lesson_text(text, &set.lessons[i]);
    free(text);
    free(raw);
    check_margins(pdf, w, h);
    check_contents(pdf, &set, pages);
    lesson_set_free(&set);
}

/* The PNG signature and the IHDR width of a file. */
static int png_width(const char *path)
{
    size_t len;
    unsigned char *d = (unsigned char *)read_file(path, &len);
    if (!d)
        fprintf(stderr, "no figure %s\n", path);
    assert_non_null(d);
    assert_true(len > 33);
    assert_memory_equal(d, "\x89PNG\r\n\x1a\n", 8);
    assert_memory_equal(d + 12, "IHDR", 4);
    int w = d[16] << 24 | d[17] << 16 | d[18] << 8 | d[19];
    free(d);
    return w;
}

static void test_markdown(void **state)
{
    (void)state;
    const char *md = in_tmp("commuting.md");
    struct run_result r;
    run_rollabv(&r, "lessons", "--print", "commuting", "-o", md, NULL);
    ok(&r);
    struct lesson_set set;
    load_builtin(&set);
    const struct lesson *l = &set.lessons[lesson_set_find(&set, "commuting")];
    char *text = read_file(md, NULL);
    assert_non_null(text);
    assert_non_null(strstr(text, "## Lesson 2. "));
    assert_non_null(strstr(text, "## Answers and explanations"));
    size_t figs = 0;
    for (const char *p = strstr(text, "]("); p; p = strstr(p + 1, "](")) {
        char name[256], want[64];
        assert_int_equal(sscanf(p + 2, "%255[^)]", name), 1);
        snprintf(want, sizeof want, "commuting-step%zu.png", figs + 1);
        assert_string_equal(name, want); /* relative, beside the .md, in step order */
        assert_true(png_width(in_tmp(name)) > 400);
        figs++;
    }
    assert_int_equal(figs, l->nsteps);
    for (size_t k = 0; k < l->nsteps; k++) {
        char title[512];
        lesson_markup(l->steps[k].title, true, title, sizeof title);
        assert_non_null(strstr(text, title));
    }
    char *check = shell("pngcheck -q '%s' 2>&1; echo rc=$?", in_tmp("commuting-step1.png"));
    assert_non_null(strstr(check, "rc=0"));
    free(check);
    free(text);
    lesson_set_free(&set);
}

/* Usage errors: exit 2, one line, and nothing in the folder afterwards. */
static void refused(const char *needle, ...)
{
    const char *argv[16];
    va_list ap;
    va_start(ap, needle);
    int n = 0;
    for (const char *a; (a = va_arg(ap, const char *)) && n < 15;)
        argv[n++] = a;
    argv[n] = NULL;
    va_end(ap);
    struct run_result r;
    run_rollab(argv, NULL, NULL, &r);
    if (r.status != 2 || !strstr(r.err, needle))
        fprintf(stderr, "expected status 2 with '%s', got %d: %s\n", needle, r.status, r.err);
    assert_int_equal(r.status, 2);
    assert_int_equal(count_lines(r.err), 1);
    assert_non_null(strstr(r.err, needle));
    assert_string_equal(r.out, "");
    run_free(&r);
}

static void test_refusals(void **state)
{
    (void)state;
    char *dir = make_temp_dir();
    char pdf[600], md[600], missing[600];
    snprintf(pdf, sizeof pdf, "%s/h.pdf", dir);
    snprintf(md, sizeof md, "%s/h.md", dir);
    snprintf(missing, sizeof missing, "%s/no/h.pdf", dir);
    refused("no lesson '99'", "lessons", "--print", "99", "-o", pdf, NULL);
    refused("no lesson 'nonsense'", "lessons", "--print", "nonsense", "-o", md, NULL);
    refused("no paper 'a5'", "lessons", "--print", "1", "--paper", "a5", "-o", pdf, NULL);
    refused("FILE.pdf or FILE.md", "lessons", "--print", "1", "-o", "x.png", NULL);
    refused("-o FILE.pdf", "lessons", "--print", "1", NULL);
    refused("go with --print", "lessons", "--paper", "letter", "-o", pdf, NULL);
    refused("h.pdf", "lessons", "--print", "1", "-o", missing, NULL);
    refused("unexpected '2'", "lessons", "--print", "1", "2", "-o", pdf, NULL);
    DIR *d = opendir(dir);
    assert_non_null(d);
    int entries = 0;
    for (struct dirent *e; (e = readdir(d));)
        entries += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
    closedir(d);
    assert_int_equal(entries, 0); /* nothing half-written */
    rm_rf(dir);
    free(dir);
}

/* The same command gives the same bytes (the PDF's date is fixed), and the PDF
 * says how to make it again. */
static void test_reproducible(void **state)
{
    (void)state;
    const char *a = in_tmp("r.pdf");
    struct run_result r;
    run_rollabv(&r, "lessons", "--print", "5", "-o", a, NULL);
    ok(&r);
    size_t la, lb;
    char *da = read_file(a, &la);
    run_rollabv(&r, "lessons", "--print", "5", "-o", a, NULL); /* the same command line */
    ok(&r);
    char *db = read_file(a, &lb);
    assert_non_null(da);
    assert_non_null(db);
    assert_int_equal(la, lb);
    assert_memory_equal(da, db, la);
    free(da);
    free(db);
    char *info = shell("pdfinfo '%s'", a);
    assert_non_null(strstr(info, "lessons --print 5 -o"));
    assert_non_null(strstr(info, "vehicle: built-in"));
    free(info);
}

/* --help tells of the handout's options, also when asked beside them. */
static void test_help(void **state)
{
    (void)state;
    struct run_result r;
    run_rollabv(&r, "lessons", "--print", "1", "--help", NULL);
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "--print N|NAME|all"));
    assert_non_null(strstr(r.out, "-o, --output FILE"));
    assert_non_null(strstr(r.out, "--paper SIZE  a4 (the default) or letter"));
    struct run_result plain;
    run_rollabv(&plain, "lessons", "--help", NULL);
    assert_string_equal(r.out, plain.out);
    run_free(&r);
    run_free(&plain);
}

/* bash completes --print with the lessons (and all) and --paper with the papers;
 * the completion asks the program, found first on PATH. */
static void test_completion(void **state)
{
    (void)state;
    char *out = shell("PATH=\"$(dirname '%s'):$PATH\" bash -c '. \"%s/completions/rollab.bash\"; "
                      "for c in --paper --print; do COMP_WORDS=(rollab lessons $c \"\"); "
                      "COMP_CWORD=3; COMPREPLY=(); _rollab; echo \"$c: ${COMPREPLY[*]}\"; done'",
                      ROLLAB_BIN, ROLLAB_SRCDIR);
    assert_non_null(strstr(out, "--paper: a4 letter\n"));
    assert_non_null(strstr(out, "--print: 1 yaw-pitch-roll 2 commuting "));
    const char *line = strstr(out, "--print: ");
    assert_non_null(line);
    const char *end = strchr(line, '\n');
    assert_non_null(end);
    assert_true(end - line > 5 && strncmp(end - 4, " all", 4) == 0);
    free(out);
}

/* The centres of the words wa and wb in a PDF, pt from the left (the first of each). */
static void words_at(const char *pdf, const char *wa, const char *wb, double *a, double *b)
{
    char *out = shell("pdftotext -bbox '%s' -", pdf);
    *a = *b = -1;
    for (const char *p = strstr(out, "<word "); p; p = strstr(p + 1, "<word ")) {
        double x0, y0, x1, y1;
        char word[16];
        if (sscanf(p, "<word xMin=\"%lf\" yMin=\"%lf\" xMax=\"%lf\" yMax=\"%lf\">%15[^<]", &x0, &y0,
                   &x1, &y1, word) != 5)
            continue;
        if (strcmp(word, wa) == 0 && *a < 0)
            *a = (x0 + x1) / 2;
        if (strcmp(word, wb) == 0 && *b < 0)
            *b = (x0 + x1) / 2;
    }
    free(out);
    assert_true(*a > 0 && *b > 0);
}

static void two_words(const char *pdf, double *a, double *b)
{
    words_at(pdf, "AAA", "BBB", a, b);
}

/* A figure to measure is drawn 1:1 (two labels 100 mm apart on the scene are
 * 100 mm apart on paper); another is scaled to the width it asks for. */
static void test_figure_scale(void **state)
{
    (void)state;
    struct scene sc;
    scene_init(&sc, 160, 40);
    scene_text(&sc, ROLE_DEFAULT, (struct vec2){30, 20}, "AAA", SCENE_ANCHOR_C);
    scene_text(&sc, ROLE_DEFAULT, (struct vec2){130, 20}, "BBB", SCENE_ANCHOR_C);
    struct doc_block b = {.kind = DOC_FIGURE, .scene = &sc, .width_mm = 80, .true_scale = 1};
    struct render_doc doc = {
        .page_w_mm = DOC_A4_W, .page_h_mm = DOC_A4_H, .blocks = &b, .nblocks = 1};
    const char *pdf = in_tmp("scale.pdf");
    double a, c;
    assert_int_equal(render_document_to_file(&doc, pdf, NULL), RB_OK);
    two_words(pdf, &a, &c);
    assert_near((c - a), 100 * PT_PER_MM, 0.2);
    /* with the check bar under it: its ticks "0" and "50" are 50 mm apart on paper */
    struct scene bar;
    scene_init(&bar, 150, SHEET_BAR_BELOW + SHEET_BAR_ABOVE);
    sheet_check_bar(&bar, 25, SHEET_BAR_BELOW);
    b.check_bar = &bar;
    assert_int_equal(render_document_to_file(&doc, pdf, NULL), RB_OK);
    words_at(pdf, "0", "50", &a, &c);
    assert_near((c - a), 50 * PT_PER_MM, 0.2);
    char *text = shell("pdftotext '%s' -", pdf);
    assert_non_null(strstr(text, "Check bar: 100 mm long when printed at 100 %"));
    free(text);
    b.true_scale = 0; /* 160 mm asked to be 80 mm wide: half size, and no bar */
    assert_int_equal(render_document_to_file(&doc, pdf, NULL), RB_OK);
    two_words(pdf, &a, &c);
    assert_near((c - a), 50 * PT_PER_MM, 0.2);
    text = shell("pdftotext '%s' -", pdf);
    assert_null(strstr(text, "Check bar"));
    free(text);
    scene_free(&bar);
    scene_free(&sc);
}

/* The handout asks full size of the figures of the steps with the ruler (lesson 8). */
static void test_measure_steps_full_size(void **state)
{
    (void)state;
    struct lesson_set set;
    load_builtin(&set);
    int i = lesson_set_find(&set, "exercise-camber");
    assert_true(i >= 0);
    struct handout h;
    char err[256];
    assert_int_equal(handout_build(&set, i, DOC_A4_W, DOC_A4_H, &h, err, sizeof err), RB_OK);
    assert_int_equal(h.nfigures, set.lessons[i].nsteps);
    int measured = 0;
    for (size_t k = 0; k < h.nfigures; k++) {
        const struct lesson_step *st = &set.lessons[i].steps[h.figures[k].step - 1];
        assert_int_equal(h.blocks[h.figures[k].block].true_scale, st->measure ? 1 : 0);
        assert_true((h.blocks[h.figures[k].block].check_bar != NULL) == st->measure);
        measured += st->measure;
    }
    assert_true(measured >= 3);
    handout_free(&h);
    lesson_set_free(&set);
}

int main(void)
{
    unsetenv("SOURCE_DATE_EPOCH");
    unsetenv("ROLLAB_LESSONS");
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_lesson_a4),
        cmocka_unit_test(test_all_letter),
        cmocka_unit_test(test_markdown),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_reproducible),
        cmocka_unit_test(test_completion),
        cmocka_unit_test(test_help),
        cmocka_unit_test(test_figure_scale),
        cmocka_unit_test(test_measure_steps_full_size),
    };
    return cmocka_run_group_tests(tests, test_tmp_setup, test_tmp_teardown);
}
