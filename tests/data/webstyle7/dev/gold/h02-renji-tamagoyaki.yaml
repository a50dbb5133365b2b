# Gold for h02-renji-tamagoyaki.txt (webstyle7, writer h: a busy parent's blog; written and annotated blind from the
# spec; CC0-1.0). One step a line; microwave only; a bentō side dish.
id: h02-renji-tamagoyaki
recipe: h02-renji-tamagoyaki.txt
steps:
  - n: 1
    tasks:
      - [spread, "U:耐熱容器", "A:ごま油", "S:薄く"]   # ? 薄く on 塗る read as degree; the bracketed size gives no code (rule 1)
  - n: 2
    tasks:
      - [crack, "U:ボウル|ボール", "F:卵"]   # 割りほぐす: the first verb decides (webstyle6 NOTES 10)
      - [add, "A:砂糖", "A:白だし", "A:水"]   # group ★
      - [mix, "S:よく"]
  - n: 3
    tasks:
      - [pour, "F:@1", "F:@2"]      # 1に2を (webstyle6 NOTES 15)
      - [cover, "U:ラップ", "S:ふんわり"]
      - [microwave, "E:レンジ|電子レンジ", "S:1分"]   # ? a sentence ending on the noun 加熱 with the verb left out (webstyle6 NOTES 9)
  - n: 4
    tasks:
      - [transfer]                  # 取り出す; いったん: not S
      - [mix, "T:フォーク", "S:ぐるぐる"]   # 全体: no code
    dropped: [comment]              # まだ生っぽくても大丈夫〜
  - n: 5
    tasks:
      - [cover, "U:ラップ"]         # もう一度: not S
      - [microwave, "S:40秒"]       # ? チン with no レンジ written, still the microwave; さらに: sequence word
  - n: 6
    tasks:
      # 熱いうちに: a state
      - [wrap, "U:ラップ"]          # 包む; a sheet that wraps is U
      - [wrap, "S:くるくる"]        # ? 巻く; くるくる as an onomatopoeic manner adverb (webstyle6 NOTES 13)
      - [shape]                     # 形を整える
      - [rest, "S:5分"]
  - n: 7
    tasks:
      - [rest]                      # ? 冷めたら after another operation: rule 14, no subject written
      - [cut]                       # 切り分ける (rule 4)
      - [add, "U:お弁当箱|弁当箱"]  # ? 詰める read as 入れる (rule 15); 詰めたらできあがり
      # ? 😊 does not end the sentence (NOTES 2), so 加熱が足りなかったら…追加してね is an optional clause inside a
      # sentence with actions (rule 8: kept); its 追加する adds heating time, not a food: no task (rule 15)
