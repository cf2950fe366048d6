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

#endif
