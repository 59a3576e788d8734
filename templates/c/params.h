  const $name$_params* p = params ? params : &$name$_default_params;
  (void)p;
