
/* pi of the description at the parameters (NULL: the defaults): the bodies' standard parameters,
 * then friction, in $name$_parameter_names' order. */
static inline void $name$_standard_parameters(const $name$_params* params, double pi[$upper$_NUM_PARAMETERS]) {
  const $name$_params* p = params ? params : &$name$_default_params;
  (void)p;
  $pi$
}

/* beta = K pi: the base parameters of any pi (physical or not), in $name$_base_parameter_names' order;
 * pi NULL: the description's, $name$_standard_parameters(NULL, pi). */
static inline void $name$_base_parameters(const double pi[$upper$_NUM_PARAMETERS], double beta[$upper$_NUM_BASE_PARAMETERS]) {
  double defaults[$upper$_NUM_PARAMETERS];
  if (!pi) {
    $name$_standard_parameters(&$name$_default_params, defaults);
    pi = defaults;
  }
  $beta$
}
