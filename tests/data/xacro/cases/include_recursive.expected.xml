
<a><inc1/><inc1/><subdir_inc1/><subdir_inc1/><inc1/></a>