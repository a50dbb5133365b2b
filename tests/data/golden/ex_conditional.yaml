# もし…ければ makes the sentence's only action conditional: dropped
rule: "2 exclusion conditional"
recipe: |
  かけつゆ
  [ingredients]
  だし 500ml
  醤油 大さじ2
  塩 少々
  [steps]
  1. 鍋にだしと醤油を入れて煮立てる。もし味が薄ければ、塩を少し足す。
expect:
  - n: 1
    tasks:
      - [add, "E:鍋", "A:だし", "A:醤油"]
      - [boil]
    dropped: [conditional]
