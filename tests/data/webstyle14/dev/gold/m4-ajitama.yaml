# Gold for m4-ajitama.txt (webstyle14, writer m: a 作り置き / meal-prep blogger; written and annotated blind from the
# spec; CC0-1.0). Recipe data, `1.`, mark ◎; a ※ PFC line in the description (not annotated).
id: m4-ajitama
recipe: m4-ajitama.txt
steps:
  - n: 1
    tasks:
      - [add, "E:小鍋|鍋", "A:醤油", "A:みりん", "A:水", "A:砂糖"]   # ◎ members
      - [boil]                        # ひと煮立ちさせる (webstyle13 NOTES 12)
      - [rest]                        # 冷ます
  - n: 2
    dropped: [comment, comment]       # ? 穴をあける has no row (webstyle13 NOTES 8: a sentence whose only verbs have no row), then its reason
  - n: 3
    tasks:
      - [boil, "E:鍋", "A:湯"]        # 沸かす; たっぷり: not S
      - [add, "F:卵", "T:お玉", "S:そっと"]   # 出したての: a noun, no task
  - n: 4
    tasks:
      - [parboil, "C:medium", "S:6分30秒"]   # ゆでる
    dropped: [comment]                # ? advice (〜と…寄ります); 転がす is listed mix but worded as a tip
  - n: 5
    tasks:
      - [transfer, "A:氷水"]          # ? 氷水にとる: 取る into something (section 3); water of any kind is A
      - [rest, "S:5分"]               # 冷やす; すぐに: not S
      - [peel]                        # 殻をむく: what a peel removes is not coded
  - n: 6
    tasks:
      - [add, "U:ジップ付き保存袋|保存袋", "F:卵", "F:@1|たれ"]   # 1のたれ (rule 10); 空気を抜いて口を閉じる: no rows
  - n: 7
    tasks:
      - [marinate, "E:冷蔵庫", "S:一晩"]   # ? 一晩: a duration
    dropped: [comment]                # ? advice (〜と味が均一に); 返す only inside it
  - n: 8
    excluded: comment                 # storage notes (2 sentences)
