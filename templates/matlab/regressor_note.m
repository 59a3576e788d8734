  % The regressors take no p (the description's geometry is in them, at which the base parameters
  % hold): tau = NAME.base_regressor(q, qd, qdd) * NAME.base_parameters().
