      else
        error('$name$:frame', '$function$: frame %g is not one of 1..%d', frame, $name$.num_frames);
      end
