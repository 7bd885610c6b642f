figures:
 È a/b: {value: 0.5, tolerance: 0.01, better: higher}
2ve_tolerance: 0.25}
