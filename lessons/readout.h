/* readout.h - the live numbers a lesson step shows beside its scene.
 *
 * A readout is named in a lesson file ("readout matrix 321") and computed here
 * from the step's current scene parameters, looked up by key, with the
 * orientation model (model/rotation.h).  Angles are read in degrees and rates in
 * deg/s, because those are the scenes' units; the text shows degrees too.
 *
 *   angles     psi theta phi                  the three angles, and in radians
 *   matrix SEQ psi theta phi                  body matrix R of eqs. (9.5)-(9.8), {v}S3 = R {v}S0;
 *                                             without SEQ the scene's "seq", else 321
 *   elemental  psi theta phi                  R3(psi), R2(theta), R1(phi), eqs. (9.6)-(9.8)
 *   nodes      psi theta phi                  line of nodes j1 = j2 (9.2), angles read back from R
 *   pair       a b                            Fig. 9.2: +a about i and b about j in both orders
 *   pqr        theta phi psi_dot theta_dot phi_dot        eq. (9.9) against (9.10), (9.12)
 *   pqr-dot    theta phi + rates + psi_ddot theta_ddot phi_ddot   exact against (9.16)
 *   axes       theta phi                      (9.13) against (9.14)
 *
 * The text is plain (UTF-8 when `unicode`, else ASCII), a few lines of at most
 * 72 columns; nothing here prints or keeps state.
 */
#ifndef ROLLAB_READOUT_H
#define ROLLAB_READOUT_H

#include <stdbool.h>
#include <stddef.h>

#include "registry.h"
#include "rotation.h"
#include "status.h"

#define READOUT_MAX_LINES 8

enum readout_kind {
    READOUT_ANGLES = 0,
    READOUT_MATRIX,
    READOUT_ELEMENTAL,
    READOUT_NODES,
    READOUT_PAIR,
    READOUT_PQR,
    READOUT_PQR_DOT,
    READOUT_AXES,
    READOUT_KIND_COUNT
};

struct readout {
    enum readout_kind kind;
    struct rot_sequence seq; /* READOUT_MATRIX: the sequence (321 unless given) */
    bool seq_given;          /* false: the scene's "seq" parameter if it has one */
};

/* One readout as lines of text. */
struct readout_text {
    char lines[READOUT_MAX_LINES][160];
    int nlines;
    int width; /* the widest line, in columns */
};

/* Read "matrix" / "matrix 313" / "pqr" (name and optional argument).  RB_EINVAL
 * with a reason in why for an unknown name or a bad argument. */
enum rb_status readout_parse(const char *name, const char *arg, struct readout *out, char *why,
                             size_t why_size);
/* The readout's name as written in files. */
const char *readout_name(enum readout_kind kind);
/* The scene parameter keys the readout reads (NULL-terminated). */
const char *const *readout_keys(enum readout_kind kind);

/* Compute and format.  def/values are the step's scene and its current values;
 * keys missing from def read as 0. */
void readout_format(const struct readout *ro, const struct fig_def *def, const double *values,
                    bool unicode, struct readout_text *out);

/* The numbers behind the readouts, for tests and for the lessons' answers. */
/* Angular velocity (p, q, r) in deg/s by the three formulas. */
struct readout_pqr {
    double exact[3];    /* (9.9) */
    double linear[3];   /* (9.10) */
    double no_pitch[3]; /* (9.12) */
};
void readout_pqr_values(double theta_deg, double phi_deg, const double rates_deg_s[3],
                        struct readout_pqr *out);
/* Fig. 9.2 experiment: out_a = +a about i then b about fixed j; out_b the reverse
 * order.  Returns the largest absolute entry of out_a - out_b. */
double readout_pair_values(double a_deg, double b_deg, struct mat3 *out_a, struct mat3 *out_b);

#endif
