source: x
rate: 2
targets:
  - {name: U, syllable: wu3, phone: u, width: [null, 0.8]}
fits: []
orderings: []
