a: !degrees 2*90
b: !radians 0.5*pi
c: 42
