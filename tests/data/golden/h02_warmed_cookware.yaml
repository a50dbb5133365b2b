# 温めた directly before a cookware noun is C:heated on the task that uses it
rule: "3a.5 warmed cookware"
recipe: |
  ガーリックトースト
  [ingredients]
  バゲット 1/2本
  オリーブオイル 大さじ1
  [steps]
  1. バゲットを1cm厚さに切る。
  2. 温めたフライパンにオリーブオイルをひき、バゲットを並べて両面を軽く焼く。
expect:
  - n: 1
    tasks:
      - [cut, "F:バゲット"]
  - n: 2
    tasks:
      - [add, "C:heated", "E:フライパン", "A:オリーブオイル"]
      - [transfer, "F:バゲット"]
      - [bake, "S:軽く"]
