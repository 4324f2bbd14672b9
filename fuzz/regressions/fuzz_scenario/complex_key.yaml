? [a, b]
: 1
duration: 1
