figures:
  a/b: {value: 0.5, tolerance: 0.01, better: higher}
  c: {value: 3, relative_tolerance: 0.25}
