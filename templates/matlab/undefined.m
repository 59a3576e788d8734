
    function varargout = $function$($args$)
      % $doc$
      % Not defined: $reason$.
      error('$name$:undefined', '%s', $message$);
    end
