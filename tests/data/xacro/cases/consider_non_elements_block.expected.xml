
<a>
  <!-- comment -->
  foo
  <a_block />
</a>