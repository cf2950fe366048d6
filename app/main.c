/* main.c - rollab's command line: dispatch to the commands of DESIGN.md.
 *
 * `rollab --help` and `rollab calc --help` are generated from the tables below,
 * so only commands that exist are listed. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"

static const struct command calc_commands[] = {
    {"rotation", "orientation matrices of a three-axis sequence (eqs. 9.1-9.8, 9.13)",
     cmd_calc_rotation},
    {"rates", "angular velocity p, q, r from angle rates (eqs. 9.9, 9.10, 9.12)",
     cmd_calc_rates},
};

static int cmd_calc(int argc, char **argv);

static const struct command commands[] = {
    {"calc", "the chapter's quantities as numbers (text or --json)", cmd_calc},
};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

static void list(FILE *f, const char *prefix, const struct command *t, size_t n)
{
    for (size_t i = 0; i < n; i++)
        fprintf(f, "  %s%-*s %s\n", prefix, (int)(18 - strlen(prefix)), t[i].name,
                t[i].summary);
}

static int main_help(void)
{
    printf("Usage: rollab COMMAND [OPTIONS]\n"
           "       rollab --help | --version | COMMAND --help\n"
           "\n"
           "rollab teaches and draws Chapter 9, \"Handling with Roll Motion\", of\n"
           "M. Guiggiani, The Science of Vehicle Dynamics.\n"
           "\n"
           "Commands:\n");
    list(stdout, "", commands, COUNT(commands));
    printf("\nCalculations (rollab calc SUB):\n");
    list(stdout, "calc ", calc_commands, COUNT(calc_commands));
    printf("\nAngles on the command line are degrees unless --radians; JSON is always SI\n"
           "(radians, rad/s, metres, newtons).  Exit status: 0 done, 1 a check answered\n"
           "wrong, 2 bad usage or input, 3 input/output failure.\n");
    return EXIT_DONE;
}

static int dispatch(const char *what, const struct command *t, size_t n, int argc,
                    char **argv)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(argv[0], t[i].name) == 0) {
            optind = 1;
            return t[i].run(argc, argv);
        }
    return cli_error("unknown %s '%s' (see 'rollab --help')", what, argv[0]);
}

static int cmd_calc(int argc, char **argv)
{
    if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        if (argc < 2) {
            fprintf(stderr, "rollab: calc needs a calculation: ");
            for (size_t i = 0; i < COUNT(calc_commands); i++)
                fprintf(stderr, "%s%s", i ? ", " : "", calc_commands[i].name);
            fputs(" (see 'rollab calc --help')\n", stderr);
            return EXIT_USAGE;
        }
        printf("Usage: rollab calc SUB [OPTIONS]\n\nCalculations:\n");
        list(stdout, "", calc_commands, COUNT(calc_commands));
        printf("\n'rollab calc SUB --help' lists each one's options, units and JSON keys.\n");
        return EXIT_DONE;
    }
    return dispatch("calculation", calc_commands, COUNT(calc_commands), argc - 1, argv + 1);
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return main_help();
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)
        return main_help();
    if (strcmp(argv[1], "--version") == 0 || strcmp(argv[1], "-V") == 0) {
        printf("rollab %s\n", ROLLAB_VERSION);
        return EXIT_DONE;
    }
    if (argv[1][0] == '-')
        return cli_error("unknown option '%s' (see 'rollab --help')", argv[1]);
    return dispatch("command", commands, COUNT(commands), argc - 1, argv + 1);
}
