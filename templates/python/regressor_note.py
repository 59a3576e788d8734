The regressors take no Params (the description's geometry is in them, at which the base
parameters hold): tau = base_regressor(q, qd, qdd) @ base_parameters().
