list: [0, 10, 30, 100, 300, 1000]
range: {from: 0, to: 90, step: 30}
number: 45
integer: 8
