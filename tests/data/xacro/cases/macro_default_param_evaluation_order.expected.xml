<a>
<f val="42"/><f val="**"/></a>