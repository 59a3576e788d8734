      if nargin < $given$ || isempty(p), p = $name$.default_params(); end
