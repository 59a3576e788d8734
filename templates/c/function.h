
/* $doc$ */
static inline $result$ $name$_$function$($args$) {
$prologue$
$body$
}
