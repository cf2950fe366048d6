/* lesson_text.c - the text side of lessons (lesson.h): the light markup of step
 * texts (\phi, _1, *emphasis*, ...) turned into terminal text, and typed number
 * answers checked against a question.  The parser is in lesson.c. */
#include "lesson.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "numparse.h"
#include "scene.h"

/* --- light markup ------------------------------------------------------- */

static const struct {
    const char *name, *utf8, *ascii;
} symbols[] = {
    {"alpha", "α", "alpha"},   {"beta", "β", "beta"},     {"gamma", "γ", "gamma"},
    {"delta", "δ", "delta"},   {"Delta", "Δ", "Delta"},   {"epsilon", "ε", "eps"},
    {"theta", "θ", "theta"},   {"phi", "φ", "phi"},       {"psi", "ψ", "psi"},
    {"omega", "ω", "omega"},   {"Omega", "Ω", "Omega"},   {"pi", "π", "pi"},
    {"deg", "°", " deg"},      {"times", "×", "x"},       {"cdot", "·", "*"},
    {"approx", "≈", "~"},      {"to", "→", "->"},         {"le", "≤", "<="},
    {"ge", "≥", ">="},         {"minus", "−", "-"},       {"ne", "≠", "!="},
    {"parallel", "∥", "||"},   {"perp", "⊥", "_|_"},      {"pm", "±", "+/-"},
};

struct sink {
    char *buf;
    size_t size, len;
};

static void put(struct sink *s, const char *str, size_t n)
{
    for (size_t i = 0; i < n; i++, s->len++)
        if (s->len + 1 < s->size)
            s->buf[s->len] = str[i];
}

static void puts_(struct sink *s, const char *str)
{
    put(s, str, strlen(str));
}

/* The symbol named at p (after the backslash); length of the name in *n. */
static int find_symbol(const char *p, size_t *n)
{
    size_t len = 0;
    while (isalpha((unsigned char)p[len]))
        len++;
    *n = len;
    for (size_t i = 0; i < sizeof symbols / sizeof symbols[0]; i++)
        if (strlen(symbols[i].name) == len && strncmp(symbols[i].name, p, len) == 0)
            return (int)i;
    return -1;
}

/* Render one script group (the text after _ or ^): a single character or {...}.
 * Returns the number of source bytes used. */
static size_t script(struct sink *s, const char *p, bool sup, bool unicode)
{
    const char *start = p, *end;
    if (*p == '{') {
        start = p + 1;
        end = strchr(start, '}');
        if (!end)
            end = start + strlen(start);
    } else {
        end = p + 1;
        size_t sn;
        if (*p == '\\' && find_symbol(p + 1, &sn) >= 0) /* "k_\phi": the symbol is the group */
            end = p + 1 + sn;
        else if ((unsigned char)*p >= 0x80) /* one whole UTF-8 character */
            while ((unsigned char)*end >= 0x80 && (unsigned char)*end < 0xC0)
                end++;
    }
    /* Unicode only when every character has a script form, so "S_{ab}" does
     * not come out half raised. */
    bool all = unicode;
    for (const char *q = start; q < end && all; q++)
        all = scene_script_char(*q, sup) != NULL;
    if (all) {
        for (const char *q = start; q < end; q++)
            puts_(s, scene_script_char(*q, sup));
    } else {
        if (sup)
            puts_(s, "^");
        else if (!unicode && end - start > 1)
            puts_(s, "_");
        for (const char *q = start; q < end; q++) {
            if (*q == '\\') {
                size_t n;
                int k = find_symbol(q + 1, &n);
                if (k >= 0) {
                    puts_(s, unicode ? symbols[k].utf8 : symbols[k].ascii);
                    q += n;
                    continue;
                }
            }
            put(s, q, 1);
        }
    }
    return (size_t)(end - p) + (*p == '{' && *end == '}');
}

size_t lesson_markup(const char *src, bool unicode, char *buf, size_t size)
{
    struct sink s = {buf, size, 0};
    bool emph = false;
    for (const char *p = src ? src : ""; *p;) {
        if (*p == '\\') {
            if (p[1] == '\\' || p[1] == '*' || p[1] == '_' || p[1] == '^' || p[1] == '{' ||
                p[1] == '}') {
                put(&s, p + 1, 1);
                p += 2;
                continue;
            }
            if (strncmp(p + 1, "dot{", 4) == 0 || strncmp(p + 1, "ddot{", 5) == 0) {
                bool two = p[1] == 'd' && p[2] == 'd';
                const char *in = p + (two ? 6 : 5), *end = strchr(in, '}');
                if (!end)
                    end = in + strlen(in);
                char inner[64];
                size_t n = (size_t)(end - in) < sizeof inner - 1 ? (size_t)(end - in)
                                                                 : sizeof inner - 1;
                memcpy(inner, in, n);
                inner[n] = '\0';
                char tmp[128];
                lesson_markup(inner, unicode, tmp, sizeof tmp);
                puts_(&s, tmp);
                if (unicode)
                    puts_(&s, two ? "\xcc\x88" : "\xcc\x87"); /* combining diaeresis / dot */
                else
                    puts_(&s, two ? "''" : "'");
                p = *end ? end + 1 : end;
                continue;
            }
            size_t n;
            int k = find_symbol(p + 1, &n);
            if (k >= 0) {
                puts_(&s, unicode ? symbols[k].utf8 : symbols[k].ascii);
                p += 1 + n;
                /* "\phi{}" lets a letter follow a symbol */
                if (p[0] == '{' && p[1] == '}')
                    p += 2;
                continue;
            }
            put(&s, p++, 1);
            continue;
        }
        if (*p == '*') {
            char c = emph ? LESSON_EMPH_OFF : LESSON_EMPH_ON;
            put(&s, &c, 1);
            emph = !emph;
            p++;
            continue;
        }
        if ((*p == '_' || *p == '^') && p[1] && p[1] != ' ') {
            p += 1 + script(&s, p + 1, *p == '^', unicode);
            continue;
        }
        if (!unicode && (unsigned char)*p >= 0x80) {
            /* UTF-8 written straight into the file: spell the ones we know */
            bool done = false;
            for (size_t i = 0; i < sizeof symbols / sizeof symbols[0] && !done; i++) {
                size_t n = strlen(symbols[i].utf8);
                if (strncmp(p, symbols[i].utf8, n) == 0) {
                    puts_(&s, symbols[i].ascii);
                    p += n;
                    done = true;
                }
            }
            if (!done) {
                puts_(&s, "?");
                p++;
                while ((unsigned char)*p >= 0x80 && (unsigned char)*p < 0xC0)
                    p++;
            }
            continue;
        }
        put(&s, p++, 1);
    }
    if (emph) {
        char c = LESSON_EMPH_OFF;
        put(&s, &c, 1);
    }
    if (size)
        buf[s.len < size ? s.len : size - 1] = '\0';
    return s.len;
}

const char *lesson_markup_check(const char *src)
{
    int stars = 0;
    for (const char *p = src; *p; p++) {
        if (*p == '\\') {
            if (strchr("\\*_^{}", p[1]) && p[1]) {
                p++;
                continue;
            }
            if (strncmp(p + 1, "dot{", 4) == 0 || strncmp(p + 1, "ddot{", 5) == 0) {
                const char *e = strchr(p, '}');
                if (!e)
                    return "\\dot{ without its closing }";
                continue;
            }
            size_t n;
            if (find_symbol(p + 1, &n) < 0)
                return n ? "unknown symbol after \\ (see lessons/README.md)"
                         : "a lone \\ (write \\\\ for a backslash)";
            p += n;
            continue;
        }
        if (*p == '*')
            stars++;
        if ((*p == '_' || *p == '^') && p[1] == '{' && !strchr(p, '}'))
            return "a { without its closing }";
    }
    if (stars % 2)
        return "an odd number of * (emphasis is *like this*; write \\* for a star)";
    return NULL;
}

/* --- answers -------------------------------------------------------------- */

static bool is_angle_unit(const char *u)
{
    return strcmp(u, "deg") == 0 || strcmp(u, "rad") == 0;
}

enum lesson_verdict lesson_check_number(const struct lesson_question *q, const char *typed,
                                        double *value)
{
    double v;
    enum numparse_unit unit;
    char text[128];
    /* a longer answer is no number anyone typed; never read a cut-off prefix */
    if (snprintf(text, sizeof text, "%s", typed ? typed : "") >= (int)sizeof text)
        return LESSON_UNREADABLE;
    /* people type the question's own unit too ("3 deg/s", "12 %") */
    size_t ul = strlen(q->unit), tl = strlen(text);
    while (tl && text[tl - 1] == ' ')
        text[--tl] = '\0';
    if (ul && !is_angle_unit(q->unit) && tl > ul && strcmp(text + tl - ul, q->unit) == 0)
        text[tl - ul] = '\0';
    if (numparse_answer(text, &v, &unit) != RB_OK)
        return LESSON_UNREADABLE;
    if (unit == NUMPARSE_UNIT_DEG || unit == NUMPARSE_UNIT_RAD) {
        if (!is_angle_unit(q->unit))
            return LESSON_BAD_UNIT;
        if (unit == NUMPARSE_UNIT_RAD && strcmp(q->unit, "deg") == 0)
            v *= 180.0 / M_PI;
        else if (unit == NUMPARSE_UNIT_DEG && strcmp(q->unit, "rad") == 0)
            v *= M_PI / 180.0;
    } else if (unit != NUMPARSE_UNIT_NONE) {
        return LESSON_BAD_UNIT;
    }
    if (value)
        *value = v;
    return fabs(v - q->answer) <= q->tolerance ? LESSON_RIGHT : LESSON_WRONG;
}
