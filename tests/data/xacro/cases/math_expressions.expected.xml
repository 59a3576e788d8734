
<a>
  <foo function="1.0"/>
</a>