classdef $name$
  $banner$
  %
  % Every function is a static method, NAME.function(q, qd, ..., p): vectors (rows or columns) of
  % nq and nv entries in, column vectors and matrices out, several results as several outputs.
  % p is a struct like NAME.default_params(), which it defaults to. A per-frame function takes the
  % frame 1..num_frames after the vectors. Straight-line code, no toolbox.
  % N states at once: N x nq and N x nv matrices, a row a state (a vector among them holds for
  % every row), give N results in one call: N x 1 for a scalar, N x rows for a vector (row k state
  % k's) and rows x cols x N for a matrix (page k state k's, M(:, :, k)). A matrix of one row is
  % one state (a vector).
$regressor_note$

  properties (Constant)
    nq = $nq$;
    nv = $nv$;
    dof = $nv$;
    num_joints = $num_joints$;
    num_frames = $num_frames$;
    floating_base = $floating_base$;
    has_friction = $has_friction$;
    joint_names = {$joint_names$};
    frame_names = {$frame_names$};
$regressor_constants$
  end

  methods (Static)
    function p = default_params()
      % The model's parameters, with the description's defaults.
      $params$
    end
$functions$
  end

  methods (Static, Access = private)
    function check_size(function_name, input, x, n)
      if numel(x) ~= n
        error('eomgen:size', '%s: %s has %d entries, expected %d', function_name, input, numel(x), n);
      end
    end

    function N = states(function_name, input, x, n, N)
      % The states of x, given N of the inputs before it: one for a vector of n entries (a row or
      % a column), size(x, 1) for an N x n matrix (a row a state), which the others match.
      if isvector(x) && numel(x) == n
        return;
      elseif isvector(x) || isempty(x)
        error('eomgen:size', '%s: %s has %d entries, expected %d', function_name, input, numel(x), n);
      elseif ndims(x) > 2
        error('eomgen:size', '%s: %s has %d dimensions, expected a vector of %d entries or an N x %d matrix', ...
              function_name, input, ndims(x), n, n);
      elseif size(x, 2) ~= n
        error('eomgen:size', '%s: %s is %d x %d, expected %d columns (an N x %d matrix: N states, one a row)', ...
              function_name, input, size(x, 1), size(x, 2), n, n);
      elseif N > 1 && size(x, 1) ~= N
        error('eomgen:size', '%s: %s has %d rows (states), the inputs before it %d', function_name, input, size(x, 1), N);
      end
      N = size(x, 1);
    end
  end
end
