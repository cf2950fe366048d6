/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The rollab developers */
/* tui.h - the lesson player: shell state, one action table, one loop.
 *
 * Each view (menu, lesson, help) is a row of view_ops in tui.c: draw(const
 * struct app *), a key hook before the table, handle(struct app *, enum action)
 * and mouse.  The loop waits for a key or a timer tick, maps the key through the
 * action table (app/tui_keys.c: tui_keys[], which also generates the help
 * screen, the footers, the too-small screen's keys and the letters no lesson
 * may take) to an action, lets the view update its state and does what the
 * handler returns (enum tui_react): nothing, a redraw, or the lesson's derived
 * state (scene, canvas, wrapped text, readouts, layout) computed afresh by
 * tui_lesson_refresh() and then a redraw, so drawing never changes state.
 * Curses is started with newterm, never initscr, so that a terminal we cannot
 * drive is a message, not an abort.
 */
#ifndef ROLLAB_TUI_H
#define ROLLAB_TUI_H

#include <stdbool.h>
#include <stddef.h>

#include "canvas.h"
#include "lesson.h"
#include "live.h"
#include "measure.h"
#include "progress.h"
#include "readout.h"
#include "scene.h"

#define TUI_MIN_COLS 80
#define TUI_MIN_ROWS 24

enum action {
    ACT_NONE = 0,
    ACT_UP, /* menu: previous lesson; lesson: scroll the text up */
    ACT_DOWN,
    ACT_DEC, /* lower the chosen parameter */
    ACT_INC,
    ACT_FOCUS_NEXT, /* choose the next parameter */
    ACT_FOCUS_PREV,
    ACT_NEXT, /* next step */
    ACT_PREV,
    ACT_HINT,
    ACT_ENTER, /* menu: open; lesson: answer the question */
    ACT_RESET, /* the step's parameters back to the lesson's values */
    ACT_PGUP,
    ACT_PGDN,
    ACT_HELP,
    ACT_BACK, /* lesson -> menu, menu -> quit, help -> where it came from */
    ACT_QUIT,
    ACT_REDRAW,
    ACT_MEASURE,     /* lesson: the ruler and protractor on / off */
    ACT_RUN_RESTART, /* lesson: run the live step steer again from t = 0 */
    ACT_RUN_PAUSE,   /* lesson: pause / resume the live run */
    ACT_RUN_BACK,    /* lesson: the live run paused, one sample back in time */
    ACT_RUN_FWD,     /* one sample on */
    ACT_RUN_BACK10,  /* ten samples back */
    ACT_RUN_FWD10,   /* ten samples on */
    ACT_RUN_START,   /* paused at t = 0 */
    ACT_RUN_END,     /* paused at the end */
    ACT_RUN_SLOW,    /* slow motion on / off */
    ACT_CUR_LEFT,    /* ruler: move the cursor one cell */
    ACT_CUR_RIGHT,
    ACT_CUR_UP,
    ACT_CUR_DOWN,
    ACT_CUR_LEFT5, /* ruler: five cells */
    ACT_CUR_RIGHT5,
    ACT_CUR_UP5,
    ACT_CUR_DOWN5,
    ACT_MARK,   /* ruler: mark the cursor's point (a fourth mark starts afresh) */
    ACT_UNMARK, /* ruler: remove the last mark */
    ACT_CLEAR_MARKS,
    ACT_CASE_NEXT, /* ruler: the next panel (case) of the drawing */
    ACT_CASE_PREV,
    ACT_SNAP,         /* ruler: the cursor onto the nearest drawn point (again: the next nearest) */
    ACT_SNAP_BACK,    /* ruler: back to the previous of those points */
    ACT_TICK,         /* the timer (no key): a live run moves on */
    ACT_NEXT_LESSON,  /* lesson: open the next lesson */
    ACT_REDO,         /* lesson: ask the step's question again (asks first) */
    ACT_RESET_LESSON, /* menu, lesson: forget the lesson's progress (asks first) */
    ACT_RESET_ALL,    /* menu, lesson: forget all progress (asks first) */
    ACT_YES,          /* confirm: do what was asked */
    ACT_ERASE,        /* typing an answer: the last character out */
    ACT_COUNT
};

/* VIEW_MEASURE is the lesson view with the ruler on: a key-table column of its
 * own, so the help lists the ruler's keys, but a->view stays VIEW_LESSON.
 * VIEW_CONFIRM likewise: the keys while a question "y / any other key" is on the
 * status line (a->confirm); VIEW_SMALL: the keys of the too-small screen;
 * VIEW_ANSWER and VIEW_CHOICE: while a number is typed or an option chosen
 * (the other keys are typed, or choose by number). */
enum view {
    VIEW_MENU = 0,
    VIEW_LESSON,
    VIEW_HELP,
    VIEW_MEASURE,
    VIEW_CONFIRM,
    VIEW_SMALL,
    VIEW_ANSWER,
    VIEW_CHOICE
};

/* One row of the action table (app/tui_keys.c). */
enum tui_key_flags {
    TK_FOOT_U = 1, /* the footers show this key in a UTF-8 terminal */
    TK_FOOT_A = 2, /* ... and in an ASCII one */
    TK_STEP = 4,   /* a step may give this letter to one of its values */
};
struct tui_key {
    int key;           /* curses key code or character */
    const char *label; /* how the help screen writes it */
    enum action action;
    unsigned views;    /* 1 << VIEW_MENU | 1 << VIEW_LESSON ... */
    const char *glyph; /* the footers' UTF-8 form ("←"), or NULL: the label */
    unsigned flags;    /* enum tui_key_flags */
};
extern const struct tui_key tui_keys[];
extern const size_t tui_key_count;
/* One line of help per action. */
const char *tui_action_help(enum action a);
/* The same said for one view ("quit" in the menu, "back to the menu" in a lesson). */
const char *tui_action_words(enum action act, enum view v);
/* The action of a key in a view, ACT_NONE when unbound. */
enum action tui_key_action(int key, enum view v);
/* The label of the first key bound to act in v ("Enter"), "" when none. */
const char *tui_key_label(enum action act, enum view v);
/* The labels of the keys bound to act in v, each once, joined by sep
 * ("Enter", "q Esc"); returns the length, 0 when none. */
size_t tui_help_keys(enum action act, enum view v, const char *sep, char *buf, size_t size);

/* A footer item: what a step must have for it to show (enum tui_foot_when, all
 * of them), the actions whose keys it shows, its word. */
enum tui_foot_when {
    FOOT_QUESTION = 1,
    FOOT_HINT = 2,
    FOOT_RULER = 4,
    FOOT_ADJUST = 8,
    FOOT_ADJUST2 = 16,
    FOOT_LIVE = 32,
};
struct tui_foot {
    enum view view;
    unsigned when;
    enum action acts[4]; /* ACT_NONE ends */
    const char *word;
};
extern const struct tui_foot tui_foots[];
extern const size_t tui_foot_count;
/* The footer items of a view ("n next", "←→ change") for a step that has the
 * things in `have`, in order of importance; returns how many (at most max). */
size_t tui_footer_items(enum view v, unsigned have, bool unicode, char items[][48], size_t max);
/* The printable keys of the menu and the lesson that no step may take for its
 * values (the lesson parser is told them: lesson_reserve_keys). */
void tui_reserved_keys(char *buf, size_t size);
/* Tell the lesson parser those keys: before any lesson is loaded for the player. */
void tui_reserve_keys(void);

/* The mouse, when the terminal has one (optional: every mouse action has a
 * key).  Curses' button masks are turned into these by tui.c, so the views
 * need no curses types; y, x are screen cells. */
enum tui_mouse_kind { MOUSE_CLICK = 0, MOUSE_DOUBLE, MOUSE_WHEEL_UP, MOUSE_WHEEL_DOWN };
/* Text lines one turn of the wheel scrolls. */
#define TUI_WHEEL_LINES 3
/* The help's line about the mouse (shown when it is on; a shorter one when narrow). */
extern const char tui_mouse_help[];
extern const char tui_mouse_help_short[];

enum answer_state { ANS_OPEN = 0, ANS_RIGHT, ANS_REVEALED };

/* A wrapped line of the text pane. */
enum tline_style { TL_PLAIN = 0, TL_TITLE, TL_HEAD, TL_HINT, TL_GOOD, TL_BAD, TL_CHOICE_SEL };
struct tline {
    char *text; /* UTF-8 with LESSON_EMPH_ON/OFF markers */
    enum tline_style style;
};

/* Screen areas, computed from the terminal size and the step. */
struct rect {
    int y, x, h, w;
};
/* Readout blocks of a step: its own, a live run's values, terms and warnings, the ruler's. */
#define TUI_MAX_READOUTS (LESSON_MAX_READOUTS + LESSON_MAX_TERMS + 2)
struct tui_layout {
    bool too_small;
    struct rect header, text, scene, controls, readouts, status, footer;
    struct rect readout[TUI_MAX_READOUTS]; /* each readout block (h: lines shown) */
    size_t nreadout;
};

/* What a handler asks of the loop (htop's HandlerResult): nothing, a redraw,
 * or the lesson's derived state computed afresh and then a redraw.  A key hook
 * adds TUI_USED when it took the key. */
enum tui_react { TUI_KEEP = 0, TUI_REDRAW = 1, TUI_REFRESH = 2, TUI_USED = 4 };
#define TUI_UNUSED TUI_KEEP

struct graphics;
struct graphics_term;

/* A live step steer (steps with a live line), app/tui_live.c. */
struct tui_live {
    struct live_result res;
    bool ok; /* res holds the run of setup */
    struct live_setup setup;
    double t;    /* run time shown, s: the time cursor */
    double seen; /* the furthest time revealed, s (curves drawn up to it) */
    bool playing;
    bool slow;    /* slow motion: a tenth of real time */
    double clock; /* monotonic seconds at the last tick */
    size_t shown; /* strips the pane had room for */
    char error[160];
};

/* The ruler and protractor (steps with a measure line), app/tui_measure.c. */
struct tui_ruler {
    bool on;         /* the cursor is out: keys of VIEW_MEASURE */
    struct vec2 cur; /* the cursor, page mm (moved by whole dots, or image pixels) */
    bool placed;     /* false: centred when the ruler comes out */
    int snap_k;      /* the cursor is on the snap_k-th nearest point to snap_from */
    bool snapped;    /* ... and has not moved since (s goes on to the next) */
    struct vec2 snap_from;
    char snap_name[40];                   /* the point it is on */
    struct vec2 marks[MEASURE_MAX_MARKS]; /* page mm */
    int nmarks;
    int panel; /* the case shown, 0.. */
    struct measure_frames frames;
    bool frames_ok;
    struct measure_fit fit;      /* the canvas's dots, or the image's pixels */
    struct readout_text readout; /* written by tui_measure_finish, shown by the lesson */
};

/* The lesson view: the open lesson and step, what the learner did, and the
 * state derived from them by tui_lesson_refresh(). */
struct tui_lesson_view {
    int idx, step; /* the open lesson (index into set), -1: none; its step */
    double values[FIG_MAX_PARAMS];
    int focus;  /* index into the step's adjust[] */
    int scroll; /* first text line shown */
    enum answer_state ans;
    int tries;
    bool hint_shown;
    char feedback[1280]; /* light markup after an answer (a verdict with its reason) */
    bool feedback_good;
    bool input_active; /* typing an answer / choosing an option */
    char input[64];
    size_t input_len;
    int choice_sel;

    /* derived by tui_lesson_refresh() */
    struct tui_layout layout;
    struct scene scene;
    bool scene_built;
    char scene_error[160];
    struct canvas canvas;
    struct tline *tlines;
    size_t ntlines;
    struct readout_text readouts[TUI_MAX_READOUTS];
    size_t nreadouts;

    struct tui_live live;
    struct tui_ruler ruler;
};

struct tui_menu_view {
    int sel; /* the chosen lesson */
};

struct tui_help_view {
    enum view from; /* where the help was opened, where any key goes back */
    int top;        /* the first row of the help's page shown (a short screen scrolls) */
};

/* The shell: what every view shares, then each view's own state. */
struct app {
    struct lesson_set *set;
    struct graphics *gfx; /* the scene as an image (app/graphics.h), or NULL: braille */
    struct progress progress;
    bool unicode, color;
    bool mouse; /* curses reports clicks and the wheel here */
    int rows, cols;
    enum view view;
    bool quit, dirty;
    char status[256];    /* one line of news for the status row */
    enum action confirm; /* a reset waiting for y on the status line, or ACT_NONE */

    struct tui_menu_view menu;
    struct tui_lesson_view les;
    struct tui_help_view help;
};

/* Do what a handler asked (enum tui_react). */
void tui_react(struct app *a, unsigned flags);

/* Run the player.  start_lesson: index into set to open at once, or -1 for the
 * menu.  Returns the exit status.  The caller has checked that stdin/stdout
 * are a terminal and TERM is usable (tui_terminal_problem). */
int tui_run(struct lesson_set *set, int start_lesson);
/* The same with the terminal's graphics (app/graphics.h; NULL: braille, or ASCII
 * when the locale is not UTF-8). */
int tui_run_graphics(struct lesson_set *set, int start_lesson, const struct graphics_term *gt);
/* Terminal images (app/tui_graphics.c): true while the scene pane is an image
 * (the braille cells and the ruler's characters are then not drawn). */
bool tui_graphics_on(const struct app *a);
/* While the scene pane is an image: one of its pixels in canvas dots, across and
 * down (the ruler's cursor steps by it); false in braille. */
bool tui_graphics_pixel(const struct app *a, double *dx, double *dy);
/* Before drawing: true when the whole screen must be repainted (an image goes). */
bool tui_graphics_begin(const struct app *a);
/* After the refresh: the image, when it changed; false when it cannot be drawn
 * (from then on the pane is braille). */
bool tui_graphics_end(const struct app *a);
/* What the image shows now (graphics.h's frame; rows 0 when none); *owned is a
 * scene to scene_free afterwards (the copy carrying the ruler), maybe empty. */
struct graphics_frame;
void tui_graphics_frame(const struct app *a, struct graphics_frame *f, struct scene *owned);
/* True when the locale (set by the caller with setlocale) writes UTF-8. */
bool tui_locale_is_utf8(void);
/* NULL when the player can run here, else a short reason ("TERM is 'dumb'"). */
const char *tui_terminal_problem(void);

/* The lesson screen's layout for a terminal size, a step with nadjust values
 * and these readouts (pure; app/tui_layout.c). */
struct tui_layout tui_layout_compute(int rows, int cols, size_t nadjust,
                                     const struct readout_text *ro, size_t nro);

/* Views. */
void tui_menu_draw(const struct app *a);
unsigned tui_menu_handle(struct app *a, enum action act);
/* The lesson under screen row y, or -1 (the rows tui_menu_draw uses). */
int tui_menu_hit(const struct app *a, int y);
unsigned tui_menu_mouse(struct app *a, enum tui_mouse_kind kind, int y, int x);
/* Mouse in the lesson view (text, controls, the ruler's scene). */
unsigned tui_lesson_mouse(struct app *a, enum tui_mouse_kind kind, int y, int x);
void tui_lesson_draw(const struct app *a);
unsigned tui_lesson_handle(struct app *a, enum action act);
/* A key before the table: the step's own parameter keys, typed answers.
 * TUI_USED is set when it was taken. */
unsigned tui_lesson_key(struct app *a, int key);
/* Open a lesson at its first step not done (tui_resume_step), or at a given step. */
void tui_lesson_open(struct app *a, int lesson);
void tui_lesson_open_at(struct app *a, int lesson, int step);
/* Recompute everything the lesson view draws (scene, canvas, text, readouts). */
void tui_lesson_refresh(struct app *a);
void tui_lesson_close(struct app *a);
/* Shared by tui_lesson.c and tui_lesson_draw.c: the open lesson and step, a
 * parameter key as a symbol ("phi_dot" -> φ̇), a value with its unit. */
const struct lesson *tui_lesson_cur(const struct app *a);
const struct lesson_step *tui_lesson_cur_step(const struct app *a);
void tui_param_label(const char *key, bool unicode, char *buf, size_t size);
void tui_value_text(double v, const char *unit, bool unicode, char *buf, size_t size);

/* Live runs (app/tui_live.c). */
/* True while the timer should tick fast (a live run is playing). */
bool tui_live_animating(const struct app *a);
/* Make sure a->les.live is the run of the step's current values (a changed value
 * runs it again from t = 0) and write its readouts (values, terms, warnings)
 * into out: how many, at most max. */
size_t tui_live_readouts(struct app *a, struct readout_text *out, size_t max);
/* The run's plot, revealed up to a->les.live.t, into sc and rendered on cv at
 * cw x ch cells (0: no room, cv emptied); NULL, or why there is no plot (maybe
 * written into why). */
const char *tui_live_plot(struct app *a, int cw, int ch, struct scene *sc, struct canvas *cv,
                          char *why, size_t size);
/* ACT_TICK and the ACT_RUN_ actions. */
unsigned tui_live_handle(struct app *a, enum action act);
void tui_live_close(struct app *a);

/* The ruler (app/tui_measure.c). */
/* Frames, the panel's band, the fit and the marks' lines, after the scene is built. */
void tui_measure_prepare(struct app *a, struct scene *sc); /* before rendering: keep the panel */
void tui_measure_finish(struct app *a, struct canvas *c);  /* after: fit, marks, readout */
/* Actions of VIEW_MEASURE and ACT_MEASURE. */
unsigned tui_measure_handle(struct app *a, enum action act);
/* Cursor and marks over the scene pane (draw only). */
void tui_measure_draw(const struct app *a);
/* A click in the scene: the ruler out, the cursor on the canvas cell at
 * (col, row) and the point marked.  False when the cell is off the drawing. */
unsigned tui_measure_click(struct app *a, int col, int row);
void tui_measure_reset(struct app *a, int panel);
/* Footer: keys as "key label" items; fits those that have room, in priority order. */
void tui_footer_fit(const struct app *a, const char *const *items, size_t n);
void tui_help_draw(const struct app *a);

/* Shared drawing helpers (tui.c). */
/* Colour pair / attributes of a role or a UI element. */
int tui_role_attr(const struct app *a, enum scene_role role);
enum ui_attr {
    UI_HEADER = 0,
    UI_FOOTER,
    UI_KEY,
    UI_FOCUS,
    UI_GOOD,
    UI_BAD,
    UI_DIM,
    UI_TITLE,
    UI_COUNT
};
int tui_ui_attr(const struct app *a, enum ui_attr what);
/* Put UTF-8 text at (y, x) within w columns, honouring emphasis markers. */
int tui_put(int y, int x, int w, const char *text, int attr, int emph_attr);
/* How far the help can scroll on this screen, after its latest draw. */
int tui_help_max_top(const struct app *a);
/* Columns of UTF-8 text (markers and combining marks take none). */
int tui_text_width(const char *s);
/* Save progress, reporting a failure on the status line. */
void tui_save_progress(struct app *a);
/* Progress of lessons (app/tui_menu.c). */
struct tui_score {
    int seen, steps, questions;
    int first, later, shown; /* right at the first try, right later, revealed */
};
void tui_lesson_score(const struct app *a, int lesson, struct tui_score *s);
/* The step a lesson opens at: its first one not seen or with a question still open. */
int tui_resume_step(const struct app *a, int lesson);
/* ACT_NEXT_LESSON, ACT_REDO, ACT_RESET_LESSON, ACT_RESET_ALL from the menu or a lesson. */
unsigned tui_progress_handle(struct app *a, enum action act);
/* A key while a->confirm waits: y does it, any other key (or a click) cancels;
 * the caller lets a resize through. */
unsigned tui_confirm_key(struct app *a, int key);
/* Set progress flags of the open step (saved at once). */
void tui_lesson_mark(struct app *a, unsigned flags);
/* A key while an answer is being typed or an option chosen (app/tui_answer.c). */
unsigned tui_answer_key(struct app *a, const struct lesson_question *q, int key);
/* Enter step s of the open lesson afresh (tui_lesson.c). */
void tui_lesson_goto(struct app *a, int s);
/* Wrap light-markup-rendered text into lines of at most width columns,
 * appending them to a's text lines with the given style and indent. */
void tui_wrap(struct app *a, const char *text, int width, enum tline_style style, int indent);
void tui_footer(const struct app *a, const char *keys);
/* The footer of a view from the action table, for a step that has `have`
 * (enum tui_foot_when). */
void tui_footer_view(const struct app *a, enum view v, unsigned have);
/* What a lesson step has, as FOOT_* flags: a question, a hint, the ruler, values to
 * change, a live run.  The footer shows the keys of these, and the help lists them. */
unsigned tui_step_features(const struct lesson_step *st);

#endif
