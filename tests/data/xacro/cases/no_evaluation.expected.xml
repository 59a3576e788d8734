
<a>
  <foo>5 -2</foo>
</a>