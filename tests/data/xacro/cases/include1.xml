<a><inc1/></a>
