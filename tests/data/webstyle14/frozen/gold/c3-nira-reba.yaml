# Gold for c3-nira-reba.html (webstyle14, writer c: a retired 町中華 cook; written and annotated blind from the spec;
# CC0-1.0). A CMS's JSON-LD script: the JSON is wrapped in /*<![CDATA[*/ … /*]]>*/ and padded with blank lines and tabs;
# recipeInstructions is ONE string whose steps are numbered lines separated by `<br>` tags (NOTES 4): each `N. ` line is
# step N. The body repeats the same text (not annotated separately).
id: c3-nira-reba
recipe: c3-nira-reba.html
steps:
  - n: 1
    tasks:
      - [cut, "F:レバー|豚レバー"]    # そぎ切り
      - [trim]                        # ? 血の塊があれば取り除く: an optional clause in a sentence with another action is kept (rule 8); the topic is coded once (NOTES 13)
  - n: 2
    tasks:
      - [wash, "A:流水"]
      - [marinate, "F:牛乳", "S:15分"]   # 牛乳に漬け: a food named as destination; 臭みを抜く: 抜く has no row
  - n: 3
    tasks:
      - [wipe, "T:キッチンペーパー", "S:しっかり"]   # 水気: what a wipe removes (rule 6)
      - [knead, "A:醤油", "A:酒", "F:おろし生姜"]   # もみ込む; ★ members
      - [rest, "S:10分"]
  - n: 4
    tasks:
      - [cut, "F:ニラ"]
      - [trim, "F:もやし"]            # ひげ根を取る
    dropped: [comment]                # advice (取らなくてもいいが…)
  - n: 5
    tasks:
      - [mix, "A:オイスターソース", "A:醤油", "A:酒", "A:砂糖"]   # 合わせる; ◎ members
  - n: 6
    tasks:
      - [sprinkle, "F:レバー|豚レバー", "F:片栗粉", "S:薄く"]   # ? 薄く of a coat is S (webstyle13 NOTES 18)
  - n: 7
    tasks:
      - [heat, "E:フライパン", "A:サラダ油", "C:medium"]
      - [transfer, "F:レバー|豚レバー"]   # 並べ入れる (rule 4)
      - [bake, "S:こんがり"]          # 両面を: not coded
      - [transfer]                    # 取り出す
  - n: 8
    tasks:
      - [add, "A:サラダ油"]           # 足す; 残りの: not a code
      - [heat, "C:high"]              # 強火にし
      - [add, "F:もやし"]
      - [stir_fry, "S:30秒"]
  - n: 9
    tasks:
      - [transfer, "F:レバー|豚レバー"]   # 戻す
      - [add, "F:ニラ", "A:オイスターソース", "A:醤油", "A:酒", "A:砂糖"]
      - [stir_fry, "C:high", "S:一気に"]   # ? 強火のまま: a state phrase naming the heat, coded on its clause's task
  - n: 10
    tasks:
      - [pour, "A:ごま油"]            # 回しかける
      - [heat_off]
    dropped: [comment]
