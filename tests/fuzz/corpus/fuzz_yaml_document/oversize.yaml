#repeat oversize
x: 1
