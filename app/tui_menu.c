/* tui_menu.c - the menu of lessons, with what the learner has done in each. */
#include "tui.h"

#include <stdio.h>
#include <string.h>

#include "curses_compat.h"

#define MENU_TOP 4 /* the first lesson's row */

/* The selected lesson's summary on up to two lines, broken at a space: the
 * first in sum, the second returned (inside sum), or NULL. */
static char *summary_split(const struct app *a, const struct lesson *l, char *sum, size_t size)
{
    lesson_markup(l->summary, a->unicode, sum, size);
    int w = a->cols - 10;
    if (tui_text_width(sum) <= w)
        return NULL;
    int col = 0;
    char *brk = NULL;
    for (char *p = sum; *p; p++) {
        if ((*p & 0xC0) != 0x80)
            col++;
        if (*p == ' ' && col <= w)
            brk = p;
    }
    if (!brk)
        return NULL;
    *brk = '\0';
    return brk + 1;
}

/* Rows a lesson takes in the menu: its line, the summary when selected, a gap. */
static int item_rows(const struct app *a, size_t i)
{
    const struct lesson *l = &a->set->lessons[i];
    if ((int)i != a->menu_sel || !l->summary)
        return 2;
    char sum[512];
    return summary_split(a, l, sum, sizeof sum) ? 4 : 3;
}

int tui_menu_hit(const struct app *a, int y)
{
    int top = MENU_TOP;
    for (size_t i = 0; i < a->set->n && top < a->rows - 4; i++) {
        int h = item_rows(a, i);
        if (y >= top && y < top + h - 1) /* the gap below belongs to no lesson */
            return (int)i;
        top += h;
    }
    return -1;
}

void tui_menu_mouse(struct app *a, enum tui_mouse_kind kind, int y, int x)
{
    (void)x; /* a lesson's whole row is its target */
    switch (kind) {
    case MOUSE_WHEEL_UP: tui_menu_handle(a, ACT_UP); return;
    case MOUSE_WHEEL_DOWN: tui_menu_handle(a, ACT_DOWN); return;
    case MOUSE_CLICK:
    case MOUSE_DOUBLE: break;
    }
    int i = tui_menu_hit(a, y);
    if (i < 0)
        return;
    /* the first click chooses, a click on the chosen one (or a double click) opens */
    if (i == a->menu_sel || kind == MOUSE_DOUBLE) {
        a->menu_sel = i;
        tui_menu_handle(a, ACT_ENTER);
    } else {
        a->menu_sel = i;
        a->dirty = true;
    }
}

void tui_menu_draw(const struct app *a)
{
    move(0, 0);
    attrset(tui_ui_attr(a, UI_HEADER));
    for (int i = 0; i < a->cols; i++)
        addch(' ');
    tui_put(0, 1, a->cols - 2, "rollab - Handling with Roll Motion: lessons",
            tui_ui_attr(a, UI_HEADER), 0);
    char buf[512];
    lesson_markup("Chapter 9 of Guiggiani, *The Science of Vehicle Dynamics*, one step at a time.",
                  a->unicode, buf, sizeof buf);
    tui_put(2, 2, a->cols - 4, buf, A_NORMAL, A_BOLD);

    int y = MENU_TOP;
    for (size_t i = 0; i < a->set->n && y < a->rows - 4; i++) {
        const struct lesson *l = &a->set->lessons[i];
        bool sel = (int)i == a->menu_sel;
        int nq = 0;
        uint64_t qmask = 0;
        for (size_t s = 0; s < l->nsteps; s++)
            if (l->steps[s].question.kind != LESSON_Q_NONE) {
                nq++;
                qmask |= (uint64_t)1 << s;
            }
        const struct progress_entry *pe = NULL;
        for (size_t k = 0; k < a->progress.n; k++)
            if (strcmp(a->progress.e[k].name, l->name) == 0)
                pe = &a->progress.e[k];
        int seen = pe ? progress_count(pe->seen, l->nsteps) : 0;
        int ans = pe ? progress_count(pe->answered & qmask, l->nsteps) : 0;
        char title[256], line[512], prog[128];
        lesson_markup(l->title, a->unicode, title, sizeof title);
        bool done = seen == (int)l->nsteps && ans == nq;
        snprintf(prog, sizeof prog, "%2d/%-2zu steps  %d/%d answered%s", seen, l->nsteps, ans,
                 nq, done ? (a->unicode ? "  ✓" : "  done") : "");
        snprintf(line, sizeof line, "%s %2d  %s", sel ? (a->unicode ? "▸" : ">") : " ", l->number,
                 title);
        int attr = sel ? tui_ui_attr(a, UI_FOCUS) : (int)A_NORMAL;
        int pw = tui_text_width(prog);
        int lw = a->cols - 6 - pw;
        move(y, 2);
        attrset(attr);
        for (int c = 0; c < a->cols - 4; c++)
            addch(' ');
        tui_put(y, 2, lw, line, attr, attr | A_BOLD);
        tui_put(y, a->cols - 3 - pw, pw, prog, attr, attr);
        y++;
        if (sel && l->summary) {
            char sum[512];
            char *rest = summary_split(a, l, sum, sizeof sum);
            int w = a->cols - 10;
            tui_put(y++, 8, w, sum, tui_ui_attr(a, UI_DIM), A_BOLD);
            if (rest)
                tui_put(y++, 8, w, rest, tui_ui_attr(a, UI_DIM), A_BOLD);
        }
        y++;
    }
    if (a->status[0])
        tui_put(a->rows - 2, 1, a->cols - 2, a->status, tui_ui_attr(a, UI_BAD), 0);
    tui_footer(a, a->unicode ? "↑↓ choose  Enter open  ? help  q quit"
                             : "Up/Down choose  Enter open  ? help  q quit");
}

void tui_menu_handle(struct app *a, enum action act)
{
    int n = (int)a->set->n;
    switch (act) {
    case ACT_UP:
        a->menu_sel = (a->menu_sel + n - 1) % n;
        break;
    case ACT_DOWN:
        a->menu_sel = (a->menu_sel + 1) % n;
        break;
    case ACT_ENTER:
        tui_lesson_open(a, a->menu_sel);
        break;
    case ACT_BACK:
        a->quit = true;
        break;
    default:
        return;
    }
    a->dirty = true;
}
