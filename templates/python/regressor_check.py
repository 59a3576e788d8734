def _check(function, name, x, size):
    if len(x) != size:
        raise ValueError(f"{function}: {name} has {len(x)} entries, expected {size}")


