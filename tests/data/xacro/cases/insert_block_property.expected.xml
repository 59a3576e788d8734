
<a>
<foo><some_block attr="2">bar</some_block></foo>
</a>