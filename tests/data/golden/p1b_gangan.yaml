# the paper's Example 1 (ガンガン煮る): an onomatopoeic adverb of manner/degree is an S code (rule 7), not a heat level
rule: "paper 1 unique expressions: ambiguous adverb"
recipe: |
  牛すじの下茹で
  [ingredients]
  牛すじ 300g
  水 1000ml
  [steps]
  1. 鍋に牛すじと水を入れ、強火でガンガン煮る。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "F:牛すじ", "A:水"]
      - [simmer, "C:high", "S:ガンガン"]
