mapping:
  labels: ["a\N", b]
