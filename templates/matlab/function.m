
    function $results$ = $function$($args$)
      % $doc$
      $ops$
$prologue$
$body$
    end
