"""$banner$

Every function takes NumPy arrays (or sequences) of the sizes nq and nv and returns floats or
NumPy arrays; several results come as a tuple, in the order the docstring names them.
N states at once: (N, nq) and (N, nv) arrays, a row a state (a vector among them holds for
every row), give N results in one call: (N,) for a float, (N, rows) for a vector and
(N, rows, cols) for a matrix, row k state k's.
$regressor_note$
"""

import numpy as np
from numpy import cos, sign, sin, sqrt

nq = $nq$
nv = $nv$
dof = nv
num_joints = $num_joints$
floating_base = $floating_base$
has_friction = $has_friction$
joint_names = [$joint_names$]
frame_names = [$frame_names$]
num_frames = len(frame_names)
$regressor_constants$


class Params:
    """The model's parameters, with the description's defaults."""

    $params$


_DEFAULT = Params()


$regressor_check$
_ndarray = np.ndarray
_arrays = (list, tuple, np.ndarray)


def _vector(x, size):
    """Whether x is one state's vector of size entries (1-D), read as given."""
    if type(x) is _ndarray:
        return x.ndim == 1 and len(x) == size
    return len(x) == size and not isinstance(x[0], _arrays)


def _states(function, names, sizes, *xs):
    """The inputs of N states and n = (N,), or of one and n = (): an (N, size) array holds N
    states, a row each, and is read transposed (x[k]: entry k of the N states); a vector of size
    entries is one state, as given, and with N states of another input it holds for each.
    """
    out, n, first = [], (), None
    for name, size, x in zip(names, sizes, xs):
        a = np.asarray(x, dtype=float)
        if a.ndim <= 1:
            if a.size != size:
                raise ValueError(f"{function}: {name} has {a.size} entries, expected {size}")
            out.append(x)
            continue
        if a.ndim > 2:
            raise ValueError(f"{function}: {name} has shape {a.shape}, expected ({size},) for one state or (N, {size}) for N")
        if a.shape[1] != size:
            raise ValueError(f"{function}: {name} has {a.shape[1]} columns, expected {size} (an (N, {size}) array: N states, one a row)")
        if n and len(a) != n[0]:
            raise ValueError(f"{function}: {name} has {len(a)} rows (states), {first} has {n[0]}")
        out.append(a.T.copy())
        n, first = (len(a),), first or name
    return (*out, n)


# States per block of a call on more: arrays of 64 kB, which the allocator reuses (larger ones it
# maps afresh and the kernel clears each time) and which stay in the cache.
_block = 8192


def _blocks(f, N, xs, extra):
    """f on N states, _block at a time, its results joined: inputs as _states returns them."""
    parts = [f(*[x.T[k:k + _block] if np.ndim(x) == 2 else x for x in xs], *extra) for k in range(0, N, _block)]
    if isinstance(parts[0], tuple):
        return tuple(np.concatenate(r) for r in zip(*parts))
    return np.concatenate(parts)
$functions$
