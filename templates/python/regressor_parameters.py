

def standard_parameters(p=None):
    """pi of the description at the Params: the bodies' standard parameters, then friction."""
    p = _DEFAULT if p is None else p
    pi = np.zeros($num_parameters$)
    $pi$
    return pi


def base_parameters(pi=None):
    """beta = K pi: the base parameters of any pi (physical or not), base_parameter_names' order.

    pi None: the description's, standard_parameters().
    """
    pi = standard_parameters() if pi is None else pi
    _check("base_parameters", "pi", pi, num_parameters)
    beta = np.zeros($num_base_parameters$)
    $beta$
    return beta
