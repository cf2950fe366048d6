/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
#define _GNU_SOURCE /* asprintf, vasprintf */
#include "handout.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exercise.h"
#include "live.h"
#include "measure.h"
#include "sheet.h"
#include "vehicle.h"

#define FIG_MAX_W 140.0 /* mm on paper: a figure leaves some margin beside it */
#define LIVE_COLS 72    /* the live plot's "cells" (2 x 4 mm each) */
#define LIVE_ROWS 26
#define ANSWER_H  18.0 /* mm of ruled space under a question */
#define TEXT_MAX  16384

/* --- storage: everything the blocks point at belongs to the handout ------------ */

static bool grow(struct handout *h, void **arr, size_t *cap, size_t n, size_t size)
{
    if (n < *cap)
        return true;
    size_t c = *cap ? *cap * 2 : 64;
    void *p = realloc(*arr, c * size);
    if (!p) {
        h->failed = 1;
        return false;
    }
    *arr = p;
    *cap = c;
    return true;
}

/* Keep a malloc'ed string (NULL: out of memory); returns it. */
static const char *keep(struct handout *h, char *s)
{
    if (!s || !grow(h, (void **)&h->strings, &h->scap, h->nstrings, sizeof *h->strings)) {
        h->failed = 1;
        free(s);
        return NULL;
    }
    h->strings[h->nstrings++] = s;
    return s;
}

static const char *keepf(struct handout *h, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static const char *keepf(struct handout *h, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *s = NULL;
    if (vasprintf(&s, fmt, ap) < 0)
        s = NULL;
    va_end(ap);
    return keep(h, s);
}

static struct doc_block *add(struct handout *h, enum doc_block_kind kind, const char *text)
{
    if (h->failed || !grow(h, (void **)&h->blocks, &h->cap, h->nblocks, sizeof *h->blocks))
        return NULL;
    struct doc_block *b = &h->blocks[h->nblocks++];
    memset(b, 0, sizeof *b);
    b->kind = kind;
    b->text = text;
    return b;
}

/* --- light markup -> pango markup ---------------------------------------------- */

/* The ASCII character whose sub- or superscript form (scene_script_char) starts p:
 * its length in *n and whether it is raised; 0 when none. */
static char script_at(const char *p, size_t *n, bool *sup)
{
    if ((unsigned char)*p < 0x80)
        return 0;
    for (int k = 0; k < 2; k++)
        for (char c = 0x21; c < 0x7f; c++) {
            const char *u = scene_script_char(c, k == 1);
            if (u && strncmp(p, u, strlen(u)) == 0) {
                *n = strlen(u);
                *sup = k == 1;
                return c;
            }
        }
    return 0;
}

/* The lesson's text in Unicode, escaped for pango, emphasis as italics and the
 * sub- and superscripts as <sub> and <sup> (the fonts lack most script digits). */
static char *to_markup(const char *light)
{
    char plain[TEXT_MAX];
    lesson_markup(light ? light : "", true, plain, sizeof plain);
    char *out = malloc(strlen(plain) * 12 + 1);
    if (!out)
        return NULL;
    size_t n = 0;
    for (const char *p = plain; *p;) {
        const char *rep = NULL;
        switch (*p) {
        case '&': rep = "&amp;"; break;
        case '<': rep = "&lt;"; break;
        case '>': rep = "&gt;"; break;
        case LESSON_EMPH_ON: rep = "<i>"; break;
        case LESSON_EMPH_OFF: rep = "</i>"; break;
        default: break;
        }
        size_t len;
        bool sup;
        char c = rep ? 0 : script_at(p, &len, &sup);
        if (c) {
            n += (size_t)sprintf(out + n, sup ? "<sup>%s</sup>" : "<sub>%s</sub>",
                                 c == '<'   ? "&lt;"
                                 : c == '>' ? "&gt;"
                                 : c == '&' ? "&amp;"
                                            : (char[]){c, 0});
            p += len;
            continue;
        }
        if (rep) {
            memcpy(out + n, rep, strlen(rep));
            n += strlen(rep);
        } else {
            out[n++] = *p;
        }
        p++;
    }
    out[n] = '\0';
    return out;
}

static const char *markup(struct handout *h, const char *light)
{
    return keep(h, to_markup(light));
}

/* One block per paragraph ("\n\n" between them). */
static void add_paragraphs(struct handout *h, enum doc_block_kind kind, const char *light)
{
    if (!light)
        return;
    for (const char *p = light; *p;) {
        const char *end = strstr(p, "\n\n");
        size_t n = end ? (size_t)(end - p) : strlen(p);
        char *one = strndup(p, n);
        if (!one) {
            h->failed = 1;
            return;
        }
        if (*one)
            add(h, kind, markup(h, one));
        free(one);
        p += n;
        while (*p == '\n')
            p++;
    }
}

size_t handout_markup_to_md(const char *m, char *buf, size_t size)
{
    static const char *const from[] = {"<i>", "</i>", "<b>", "</b>", "&lt;", "&gt;", "&amp;"};
    /* "<" and "&" stay entities: Markdown would take "<word" for HTML */
    static const char *const to[] = {"*", "*", "**", "**", "&lt;", ">", "&amp;"};
    size_t n = 0;
    for (const char *p = m; *p;) {
        const char *rep = NULL;
        size_t skip = 1;
        for (size_t k = 0; k < sizeof from / sizeof from[0] && !rep; k++)
            if (strncmp(p, from[k], strlen(from[k])) == 0)
                rep = to[k], skip = strlen(from[k]);
        char one[2] = {*p, '\0'};
        if (!rep && (*p == '*' || *p == '_' || *p == '`' || *p == '\\'))
            one[0] = '\\', one[1] = *p; /* a literal character, not Markdown */
        const char *s = rep ? rep : one;
        size_t len = rep ? strlen(rep) : (one[0] == '\\' ? 2 : 1);
        for (size_t k = 0; k < len; k++, n++)
            if (n + 1 < size)
                buf[n] = s[k];
        p += skip;
    }
    if (size)
        buf[n < size ? n : size - 1] = '\0';
    return n;
}

/* --- a step's parts -------------------------------------------------------------- */

/* "°" for the lessons' "deg" units, else the unit as written. */
static const char *unit_shown(const char *unit)
{
    if (strcmp(unit, "deg") == 0)
        return "°";
    if (strcmp(unit, "deg/s") == 0)
        return " °/s";
    if (strcmp(unit, "deg/s^2") == 0)
        return " °/s²";
    return unit;
}

/* "ψ = 30°, θ = 20°": the values the learner may change, as the step opens. */
static void values_text(const struct lesson_step *st, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < st->nadjust && n < size; i++) {
        const struct fig_param_spec *ps = &st->scene->params[st->adjust[i].param];
        double v = st->values[st->adjust[i].param];
        char sym[64] = "", light[48];
        /* psi, psi_dot, phi_ddot: the symbol, dotted as the chapter writes rates */
        size_t kl = strcspn(ps->key, "_");
        const char *dots = strcmp(ps->key + kl, "_dot") == 0    ? "dot"
                           : strcmp(ps->key + kl, "_ddot") == 0 ? "ddot"
                                                                : NULL;
        if (dots)
            snprintf(light, sizeof light, "\\%s{\\%.*s}", dots, (int)kl, ps->key);
        else
            snprintf(light, sizeof light, "\\%s", ps->key);
        if ((dots || !ps->key[kl]) && !lesson_markup_check(light))
            lesson_markup(light, true, sym, sizeof sym);
        const char *name = readout_value_name(ps->key, v, true);
        char val[64];
        if (name)
            snprintf(val, sizeof val, "%s", name);
        else
            snprintf(val, sizeof val, "%g%s%s", v,
                     ps->unit && *ps->unit && strcmp(ps->unit, "deg") &&
                             *unit_shown(ps->unit) != ' '
                         ? " "
                         : "",
                     ps->unit ? unit_shown(ps->unit) : "");
        n += (size_t)snprintf(buf + n, size - n, "%s%s = %s", i ? ", " : "", *sym ? sym : ps->key,
                              val);
    }
}

/* The check bar drawn under the figures to measure (the exercise sheets' own): a
 * 100 mm bar on a strip 150 mm wide, built once per handout.  NULL when out of
 * memory: the figure goes without. */
static const struct scene *check_bar(struct handout *h)
{
    if (!h->check_bar && (h->check_bar = calloc(1, sizeof *h->check_bar))) {
        scene_init(h->check_bar, 150.0, SHEET_BAR_BELOW + SHEET_BAR_ABOVE);
        sheet_check_bar(h->check_bar, (150.0 - SHEET_BAR_MM) / 2, SHEET_BAR_BELOW);
    }
    return h->check_bar;
}

static void add_scene_figure(struct handout *h, struct scene *sc, const char *caption, int lesson,
                             int step)
{
    if (!grow(h, (void **)&h->scenes, &h->sccap, h->nscenes, sizeof *h->scenes) ||
        !grow(h, (void **)&h->figures, &h->fcap, h->nfigures, sizeof *h->figures)) {
        scene_free(sc);
        free(sc);
        return;
    }
    h->scenes[h->nscenes++] = sc;
    struct doc_block *b = add(h, DOC_FIGURE, caption);
    if (!b)
        return;
    b->scene = sc;
    b->width_mm = fmin(sc->width_mm, FIG_MAX_W);
    h->figures[h->nfigures++] = (struct handout_figure){h->nblocks - 1, lesson, step};
}

static void add_table(struct handout *h, const char *caption, const struct readout_text *t)
{
    if (!t->nlines)
        return;
    const char **rows = calloc((size_t)t->nlines, sizeof *rows);
    if (!rows || !keep(h, (char *)rows)) {
        h->failed = 1;
        return;
    }
    for (int i = 0; i < t->nlines; i++)
        rows[i] = keepf(h, "%s", t->lines[i]);
    if (h->nblocks && (h->blocks[h->nblocks - 1].kind == DOC_FIGURE ||
                       h->blocks[h->nblocks - 1].kind == DOC_TABLE))
        h->blocks[h->nblocks - 1].keep_next = 1; /* a scene and its numbers together */
    struct doc_block *b = add(h, DOC_TABLE, caption);
    if (b) {
        b->rows = rows;
        b->nrows = (size_t)t->nlines;
    }
}

/* A live step: the step steer run to its end, plotted, and its numbers there. */
static enum rb_status add_live(struct handout *h, const struct lesson_step *st, int lesson,
                               int step)
{
    struct live_setup setup;
    struct live_result r;
    live_setup_of(st->scene, st->values, &setup);
    enum rb_status s = live_run_car(&setup, h->car, &r);
    if (s != RB_OK)
        return s;
    struct scene *sc = calloc(1, sizeof *sc);
    size_t shown;
    if (sc)
        scene_init(sc, 100, 100);
    if (!sc || (s = live_plot_scene(&r, &st->live, setup.duration_s, -1, LIVE_COLS, LIVE_ROWS, sc,
                                    &shown)) != RB_OK) {
        if (sc)
            scene_free(sc);
        free(sc);
        live_result_free(&r);
        return sc ? s : RB_ENOMEM;
    }
    add_scene_figure(h, sc,
                     keepf(h, "A step steer of %g° at %g km/h, run for %g s on the %s",
                           setup.steer_deg, setup.speed_kmh, setup.duration_s,
                           h->car ? "teacher's car (--vehicle)" : "built-in car"),
                     lesson, step);
    struct readout_text t;
    live_format_values(&r, &st->live, setup.duration_s, "(the end of the run)", true, &t);
    add_table(h, "The numbers at the end of the run", &t);
    for (size_t i = 0; i < st->nterms; i++) {
        live_format_terms(&r, st->terms[i], setup.duration_s, true, &t);
        add_table(h, keepf(h, "The terms of the %s equation", live_terms_name(st->terms[i])), &t);
    }
    live_result_free(&r);
    return RB_OK;
}

/* The player's masked lines, with the reason in a handout's words. */
static void hide_lines(struct readout_text *t, unsigned hide)
{
    int n = t->nlines;
    readout_hide_lines(t, hide);
    if (t->nlines > n)
        snprintf(t->lines[t->nlines - 1], sizeof t->lines[0], "%s",
                 "? hidden: the question asks for it (answers in the appendix)");
}

static enum rb_status add_scene(struct handout *h, const struct lesson_step *st, int lesson,
                                int step)
{
    if (st->has_live)
        return add_live(h, st, lesson, step);
    struct vehicle veh;
    if (h->car)
        veh = *h->car;
    else
        vehicle_default(&veh);
    struct scene *sc = calloc(1, sizeof *sc);
    if (!sc)
        return RB_ENOMEM;
    scene_init(sc, 100, 100);
    enum rb_status s = st->scene->build(&veh, st->values, sc);
    if (s != RB_OK) {
        scene_free(sc);
        free(sc);
        return s;
    }
    char vals[512], title[600];
    values_text(st, vals, sizeof vals);
    const struct fig_def *d = st->scene;
    snprintf(title, sizeof title, "%s%s%s%s%s", d->title ? d->title : d->id,
             d->book_figure ? " (after " : "", d->book_figure ? d->book_figure : "",
             d->book_figure ? ")" : "",
             !*vals ? ""
             : !d->book_figure && d->title && *d->title && d->title[strlen(d->title) - 1] == '?'
                 ? " At "
                 : ", at ");
    char *cap = NULL;
    if (asprintf(&cap, "%s%s%s", title, vals,
                 st->measure ? ".  Drawn at full size: print at 100 % (not \"fit to page\") to "
                               "measure it with a ruler"
                             : "") < 0)
        cap = NULL;
    add_scene_figure(h, sc, markup(h, cap), lesson, step);
    free(cap);
    if (st->measure && h->nblocks && h->blocks[h->nblocks - 1].kind == DOC_FIGURE) {
        h->blocks[h->nblocks - 1].true_scale = 1;
        h->blocks[h->nblocks - 1].check_bar = check_bar(h);
    }
    for (size_t i = 0; i < st->nreadouts; i++) {
        struct readout_text t;
        readout_format_car(&st->readouts[i], st->scene, st->values, true, h->car, &t);
        if (st->question.kind != LESSON_Q_NONE && st->readout_hide[i])
            hide_lines(&t, st->readout_hide[i]);
        add_table(h,
                  keepf(h, "Live numbers at these values (readout %s)",
                        readout_name(st->readouts[i].kind)),
                  &t);
    }
    return RB_OK;
}

/* The unit a question's answer is written in, for the answer space. */
static const char *answer_unit(const struct lesson_question *q)
{
    if (q->kind == LESSON_Q_EXERCISE)
        return q->ex_camber ? "degrees" : "a pure number";
    if (q->kind == LESSON_Q_CHOICE)
        return NULL;
    return *q->unit ? q->unit : "no unit";
}

static void add_question(struct handout *h, const struct lesson_step *st, int qno)
{
    const struct lesson_question *q = &st->question;
    if (q->kind == LESSON_Q_NONE)
        return;
    char *prompt = to_markup(q->prompt);
    struct doc_block *p =
        add(h, DOC_PARA, keepf(h, "<b>Question %d.</b> %s", qno, prompt ? prompt : ""));
    free(prompt);
    if (p)
        p->keep_next = 1;
    for (size_t i = 0; i < q->nchoices; i++) {
        char *c = to_markup(q->choices[i]);
        if ((p = add(h, DOC_PARA, keepf(h, "    (%c)  %s", 'a' + (int)i, c ? c : ""))))
            p->keep_next = 1;
        free(c);
    }
    const char *unit = answer_unit(q);
    struct doc_block *b =
        add(h, DOC_ANSWER,
            unit ? keepf(h, "Your answer (%s):", unit) : keep(h, strdup("Your choice:")));
    if (b)
        b->height_mm = q->kind == LESSON_Q_CHOICE ? 10.0 : ANSWER_H;
}

/* --- the appendix -------------------------------------------------------------- */

static void exercise_answer_text(const struct lesson_step *st, char *buf, size_t size)
{
    const struct lesson_question *q = &st->question;
    struct exercise_set set;
    struct exercise_solution sol;
    double phi;
    enum rb_status s = measure_exercise_of(st->scene, st->values, &set, &phi);
    if (!s)
        s = exercise_solve(&set.axle[q->ex_case], phi, &sol);
    if (s)
        snprintf(buf, size, "(this case cannot be solved: %s)", rb_strerror(s));
    else if (q->ex_camber)
        snprintf(buf, size, "Δγ = %+.2f° (case %d)", sol.camber * 180 / M_PI, q->ex_case + 1);
    else
        snprintf(buf, size, "(q − b)/b = %+.2f (case %d)", sol.ratio, q->ex_case + 1);
}

static void answer_text(const struct lesson_step *st, char *buf, size_t size)
{
    const struct lesson_question *q = &st->question;
    if (q->kind == LESSON_Q_EXERCISE) {
        exercise_answer_text(st, buf, size);
    } else if (q->kind == LESSON_Q_CHOICE) {
        char *c = to_markup(q->choices[q->correct]);
        snprintf(buf, size, "(%c) %s", 'a' + q->correct, c ? c : "");
        free(c);
    } else {
        snprintf(buf, size, "%g%s%s (within ± %g)", q->answer, *q->unit ? " " : "",
                 unit_shown(q->unit), q->tolerance);
    }
}

static void add_solution(struct handout *h, const struct lesson *l, size_t k, int qno)
{
    const struct lesson_step *st = &l->steps[k];
    const struct lesson_question *q = &st->question;
    char ans[TEXT_MAX / 4];
    answer_text(st, ans, sizeof ans);
    char *title = to_markup(st->title);
    add(h, DOC_PARA,
        keepf(h, "<b>Question %d</b> (lesson %d, step %zu: %s).  Answer: <b>%s</b>", qno, l->number,
              k + 1, title ? title : "", ans));
    free(title);
    if (q->hint) {
        char *hint = to_markup(q->hint);
        add(h, DOC_NOTE, keepf(h, "<i>Hint:</i> %s", hint ? hint : ""));
        free(hint);
    }
    for (size_t i = 0; i < q->nwrong; i++) {
        char *m = to_markup(q->wrong[i].message);
        add(h, DOC_NOTE, keepf(h, "<i>If you found %g:</i> %s", q->wrong[i].value, m ? m : ""));
        free(m);
    }
    add_paragraphs(h, DOC_NOTE, q->explain);
}

static void add_appendix(struct handout *h, const struct lesson_set *set, size_t from, size_t to)
{
    add(h, DOC_HEADING, keep(h, strdup("Answers and explanations")));
    add(h, DOC_NOTE,
        keepf(h,
              "Try the questions first: the answers are checked the same way in the "
              "player, 'rollab lessons N'.%s",
              h->car ? "  The answers are those of the car given with --vehicle; a worked "
                       "number in an explanation is the built-in car's."
                     : ""));
    int qno = 0;
    for (size_t i = from; i < to; i++) {
        const struct lesson *l = &set->lessons[i];
        for (size_t k = 0; k < l->nsteps; k++)
            if (l->steps[k].question.kind != LESSON_Q_NONE)
                add_solution(h, l, k, ++qno);
    }
}

/* --- the whole ------------------------------------------------------------------- */

static void add_heading(struct handout *h, const struct lesson *l)
{
    char *title = to_markup(l->title);
    add(h, DOC_HEADING, keepf(h, "Lesson %d. %s", l->number, title ? title : ""));
    free(title);
    if (l->summary)
        add(h, DOC_NOTE, keep(h, to_markup(l->summary)));
    h->headed = l->number;
}

static enum rb_status add_lesson(struct handout *h, const struct lesson *l, int *qno, char *err,
                                 size_t err_size)
{
    if (h->headed != l->number)
        add_heading(h, l);
    for (size_t k = 0; k < l->nsteps; k++) {
        const struct lesson_step *st = &l->steps[k];
        char *t = to_markup(st->title);
        add(h, DOC_SUBHEADING, keepf(h, "%d.%zu  %s", l->number, k + 1, t ? t : ""));
        free(t);
        add_paragraphs(h, DOC_PARA, st->text);
        enum rb_status s = add_scene(h, st, l->number, (int)k + 1);
        if (s != RB_OK) {
            snprintf(err, err_size, "%s: step %zu: scene '%s' cannot be drawn: %s", l->file, k + 1,
                     st->scene->id, rb_strerror(s));
            return s;
        }
        if (st->question.kind != LESSON_Q_NONE)
            add_question(h, st, ++*qno);
    }
    return RB_OK;
}

static void add_front(struct handout *h, int which)
{
    if (which < 0)
        add(h, DOC_TITLE, keep(h, strdup("The orientation and roll of a vehicle body")));
    if (which < 0)
        add(h, DOC_CONTENTS, keep(h, strdup("Contents")));
    add(h, DOC_NOTE,
        keepf(h,
              "A handout of rollab's lessons on Chapter 9 of M. Guiggiani, <i>The Science of "
              "Vehicle Dynamics</i>.  Every drawing and number is the program's own, for %s at "
              "the values each step opens with; in the player ('rollab lessons') you can "
              "change them.  Where a step names keys it speaks of the player: on paper, "
              "measure the full-size drawings with a ruler and a protractor.  Write your "
              "answers in the ruled spaces; the answers and explanations are in the "
              "appendix.%s",
              h->car ? "the car of the parameter file given with --vehicle" : "the built-in car",
              h->car ? "  The drawings, tables and answers are that car's; the worked numbers "
                       "quoted in the texts, hints and explanations are the built-in car's."
                     : ""));
}

enum rb_status handout_build(const struct lesson_set *set, int which, double page_w_mm,
                             double page_h_mm, struct handout *out, char *err, size_t err_size)
{
    memset(out, 0, sizeof *out);
    out->car = set->vehicle;
    size_t from = which < 0 ? 0 : (size_t)which, to = which < 0 ? set->n : (size_t)which + 1;
    int qno = 0;
    if (which >= 0)
        add_heading(out, &set->lessons[which]);
    add_front(out, which);
    for (size_t i = from; i < to; i++) {
        enum rb_status s = add_lesson(out, &set->lessons[i], &qno, err, err_size);
        if (s != RB_OK) {
            handout_free(out);
            return s;
        }
    }
    if (qno)
        add_appendix(out, set, from, to);
    if (out->failed) {
        handout_free(out);
        snprintf(err, err_size, "out of memory");
        return RB_ENOMEM;
    }
    char plain[512];
    lesson_markup(which >= 0 ? set->lessons[which].title : "Chapter 9 lessons", true, plain,
                  sizeof plain);
    for (char *p = plain; *p; p++)
        if (*p == LESSON_EMPH_ON || *p == LESSON_EMPH_OFF)
            memmove(p, p + 1, strlen(p)), p--;
    out->title_plain = strdup(plain);
    out->doc = (struct render_doc){.title = out->title_plain,
                                   .subject = "rollab lessons on Chapter 9 of Guiggiani, "
                                              "The Science of Vehicle Dynamics",
                                   .footer = out->title_plain,
                                   .page_w_mm = page_w_mm,
                                   .page_h_mm = page_h_mm,
                                   .blocks = out->blocks,
                                   .nblocks = out->nblocks};
    return RB_OK;
}

void handout_free(struct handout *h)
{
    if (h->check_bar) {
        scene_free(h->check_bar);
        free(h->check_bar);
    }
    for (size_t i = 0; i < h->nstrings; i++)
        free(h->strings[i]);
    for (size_t i = 0; i < h->nscenes; i++) {
        scene_free(h->scenes[i]);
        free(h->scenes[i]);
    }
    free(h->strings);
    free(h->scenes);
    free(h->blocks);
    free(h->figures);
    free(h->title_plain);
    memset(h, 0, sizeof *h);
}
