
<a><!-- comment --> text <b>bar</b></a>