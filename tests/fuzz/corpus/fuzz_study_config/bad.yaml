list: 30
range: {from: 0, to: 7, step: 2}
