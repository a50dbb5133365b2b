# 湯を沸かし、沸騰したら… restates the boil just instructed: one boil (as 焼き、焼き目がついたら is one bake)
rule: "3a.2a restated boil"
recipe: |
  ほうれん草の下茹で
  [ingredients]
  ほうれん草 1束
  [steps]
  1. 鍋に湯を沸かし、沸騰したらほうれん草を入れる。
  2. 30秒茹でて水にとる。
expect:
  - n: 1
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [add, "F:ほうれん草"]
  - n: 2
    tasks:
      - [parboil, "S:30秒"]
      - [transfer, "A:水"]                         # 取る into something is transfer; the water is where it goes
