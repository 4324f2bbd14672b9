scenario: {duration: 1, pushes: [{t: 0.5, force: [1, 0, 0], duration: 0.1}]}
axes: [{key: pushes.99999999999999999999.t, values: [1]}]
