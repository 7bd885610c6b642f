figures:
 ? a/b: {value:q 0.4,
  c:‡évalue: 3, relative_tce: 0.25}
