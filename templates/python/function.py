

def $function$($args$):
    """$doc$
    $ops$
    """
    n = ()
    if not $vectors$:
        $inputs$, n = _states("$function$", ($names$), ($sizes$), $inputs$)
        if n[0] > _block:
            return _blocks($function$, n[0], $input_tuple$, $extra_tuple$)
$prologue$
$body$
