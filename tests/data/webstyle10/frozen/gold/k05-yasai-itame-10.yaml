# Gold for k05-yasai-itame-10.txt (webstyle10, writer k: a restaurant kitchen manual; written and annotated blind
# from the spec; CC0-1.0).
id: k05-yasai-itame-10
recipe: k05-yasai-itame-10.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:キャベツ"]           # parallel construction, the verb elided (rule 4)
      - [cut, "F:にんじん"]
      - [cut, "F:ニラ"]
      - [cut, "F:豚肉|豚バラ肉"]      # ? 豚肉は3cm幅。: a verbless sentence continuing the parallel list across 。
  - n: 2
    tasks:
      - [wash, "F:もやし"]
      - [drain, "U:ザル", "S:よく"]   # ? ザルにあげ、水気をよく切る: the second clause restates the drain just instructed (rule 2a), one task with the codes of both
  - n: 3
    tasks:
      - [heat, "E:中華鍋", "C:high"]  # 煙が出るまで: a state; ? 中華鍋 typed E
      - [add, "A:ラード"]             # ラード: a fat, A
      - [rest]                        # ? なじませる (oil over the pan): the listed rest row as written (webstyle9 NOTES 10); 鍋肌: no code
  - n: 4
    tasks:
      - [add, "F:豚肉|豚バラ肉"]
      - [stir_fry]
      - [sprinkle, "A:塩", "A:こしょう"]
  - n: 5
    tasks:
      - [add, "F:にんじん", "F:キャベツ"]
      - [stir_fry, "S:1分"]
      - [add, "F:もやし"]
  - n: 6
    tasks:
      - [add, "A:鶏ガラスープの素", "A:オイスターソース"]
      - [stir_fry, "S:手早く"]        # 炒め合わせる
  - n: 7
    tasks:
      - [add, "F:ニラ"]
      - [heat_off]
      - [pour, "A:ごま油"]            # 回しかける
  - n: 8
    tasks:
      - [transfer, "U:皿"]            # 盛る
    dropped: [comment, comment]       # a batch limit; 分ける has no row (webstyle9 NOTES 12)
