/*
 $banner$
 *
 * Every function takes plain arrays (q: NQ entries, qd, qdd and tau: NV), the parameters (NULL: the
 * defaults) and writes its results to the arrays given last, matrices row-major. No allocation,
 * no loops; <math.h> only. A per-frame function returns -1 for a frame out of range, else 0.
$regressor_note$
 */
#ifndef EOMGEN_$upper$_H
#define EOMGEN_$upper$_H

#include <math.h>

#define $upper$_NQ $nq$
#define $upper$_NV $nv$
#define $upper$_NUM_JOINTS $num_joints$
#define $upper$_NUM_FRAMES $num_frames$
#define $upper$_FLOATING_BASE $floating_base$
#define $upper$_HAS_FRICTION $has_friction$

$regressor_constants$
/* The model's parameters. */
typedef struct {
  $fields$
} $name$_params;

/* The description's values. */
static const $name$_params $name$_default_params = {$defaults$};

static inline double $name$_sign(double x) { return (double)((x > 0) - (x < 0)); }
$functions$

#endif /* EOMGEN_$upper$_H */
