# 水気を切ったツナ gives drain (水気 not coded, rule 6), then the main verb with the same food
rule: "3a.2 relative clause drain"
recipe: |
  コーンツナサラダ
  [ingredients]
  ツナ 1缶
  コーン 大さじ3
  マヨネーズ 大さじ2
  [steps]
  1. コーンと水気を切ったツナをボウルに入れ、マヨネーズで和える。
expect:
  - n: 1
    tasks:
      - [drain, "F:ツナ"]
      - [add, "F:コーン", "F:ツナ", "U:ボウル"]
      - [mix, "A:マヨネーズ"]
