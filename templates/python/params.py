    p = _DEFAULT if p is None else p
