
<a>
  <foo>bar</foo>
  <bar>foo</bar>
</a>