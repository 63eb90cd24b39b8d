#repeat 3000
- [1, 2, &k {a: *k}]
