 * The regressors take no parameters (the description's geometry is in them, at which the base
 * parameters hold): tau = Y_b beta for Y_b of NAME_base_regressor (NV x NUM_BASE_PARAMETERS,
 * row-major) and beta of NAME_base_parameters.
