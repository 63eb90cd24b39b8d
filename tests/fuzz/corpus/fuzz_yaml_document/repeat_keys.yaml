#repeat 600
key: &v [1, 2, 3]
other: *v
