a: !!str 100
b: !foo {c: 1}
c: !!seq [1]
d: !!binary aGVsbG8=
%TAG ! tag:example.com:
