# --regressor: the standard parameters pi (regressor, standard_parameters) and the base parameters
# beta (base_regressor, base_parameters), in these orders.
num_parameters = $num_parameters$
parameter_names = [$parameter_names$]
num_base_parameters = $num_base_parameters$
base_parameter_names = [$base_parameter_names$]
