<a><subdir_inc1/></a>
