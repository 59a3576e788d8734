<a><inc2/></a>
