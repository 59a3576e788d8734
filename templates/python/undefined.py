

def $function$($args$):
    """$doc$

    Not defined: $reason$.
    """
    raise NotImplementedError($message$)
