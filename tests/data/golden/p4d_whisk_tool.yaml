# 泡立て器 is a T word, not the whisk verb: 泡立て器で泡立てる is one whisk task
rule: "paper 4 word segmentation: whisk"
recipe: |
  メレンゲ
  [ingredients]
  卵白 2個分
  砂糖 30g
  [steps]
  1. ボウルに卵白を入れ、泡立て器で泡立てる。
  2. 砂糖を少しずつ加えながら、しっかり泡立てる。
expect:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:卵白"]
      - [whisk, "T:泡立て器"]
  - n: 2
    tasks:
      - [add, "A:砂糖", "S:少しずつ"]
      - [whisk, "S:しっかり"]
