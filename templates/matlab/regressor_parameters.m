
    function pi = standard_parameters(p)
      % pi of the description at the Params: the bodies' standard parameters, then friction.
      if nargin < 1 || isempty(p), p = $name$.default_params(); end
      pi = zeros($num_parameters$, 1);
      $pi$
    end

    function beta = base_parameters(pi)
      % beta = K pi: the base parameters of any pi (physical or not), base_parameter_names' order.
      % pi omitted or []: the description's, standard_parameters().
      if nargin < 1 || isempty(pi), pi = $name$.standard_parameters(); end
      $name$.check_size('base_parameters', 'pi', pi, $name$.num_parameters);
      beta = zeros($num_base_parameters$, 1);
      $beta$
    end
