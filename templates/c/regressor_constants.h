/* --regressor: the standard parameters pi (regressor, standard_parameters) and the base
 * parameters beta (base_regressor, base_parameters), in these orders. */
#define $upper$_NUM_PARAMETERS $num_parameters$
#define $upper$_NUM_BASE_PARAMETERS $num_base_parameters$
static const char* const $name$_parameter_names[$upper$_NUM_PARAMETERS] = {$parameter_names$};
static const char* const $name$_base_parameter_names[$upper$_NUM_BASE_PARAMETERS] = {$base_parameter_names$};

