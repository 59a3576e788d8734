
/* $function$: not defined: $reason$. */
