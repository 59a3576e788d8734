    raise ValueError(f"$function$: frame {frame} is not one of 0..{num_frames - 1}")
