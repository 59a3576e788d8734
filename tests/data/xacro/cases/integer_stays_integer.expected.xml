
<a>
  <test number="100" />
</a>