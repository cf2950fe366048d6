/* commands.h - every command's entry point.  argv[0] is the command's own name
 * ("rotation" for `rollab calc rotation`); each returns the exit status. */
#ifndef ROLLAB_COMMANDS_H
#define ROLLAB_COMMANDS_H

struct command {
    const char *name;
    const char *summary; /* one line for `rollab --help` */
    int (*run)(int argc, char **argv);
};

/* `rollab calc SUB`: the sub-commands, in app/cmd_*.c */
int cmd_calc_rotation(int argc, char **argv);
int cmd_calc_rates(int argc, char **argv);
/* app/cmd_axle.c, app/cmd_vehicle.c */
int cmd_calc_axle(int argc, char **argv);
int cmd_calc_vehicle(int argc, char **argv);
int cmd_vehicle(int argc, char **argv);
/* app/cmd_modes.c */
int cmd_calc_modes(int argc, char **argv);

/* app/cmd_figures.c */
int cmd_figures(int argc, char **argv);
int cmd_figure(int argc, char **argv);

/* app/cmd_simulate.c */
int cmd_simulate(int argc, char **argv);

/* app/cmd_check.c */
int cmd_check(int argc, char **argv);

/* app/cmd_lessons.c: the lesson player in the terminal */
int cmd_lessons(int argc, char **argv);

#endif
