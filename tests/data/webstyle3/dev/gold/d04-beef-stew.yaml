# Gold for d04-beef-stew.txt (batch B, written and annotated blind from the spec by helper H8; CC0-1.0).
# Steps are blocks separated by blank lines; each line of a block ends a sentence.
id: d04-beef-stew
recipe: d04-beef-stew.txt
steps:
  - n: 1
    tasks:
      - [cut, "F:牛肉|牛すね肉"]
      - [sprinkle, "A:塩", "A:こしょう"]
      - [knead]
      - [rest, "S:15分"]
      # the just-before-baking clause is not an operation (as in puripuri-1 step 2)
      - [wipe, "T:ペーパータオル"]
      - [sprinkle, "F:小麦粉", "S:薄く"]   # degree of coating, not the size of a cut
    dropped: [not-procedure, comment, comment, comment]   # heading line; two explanatory remarks; POINT line
  - n: 2
    tasks:
      - [cut, "F:玉ねぎ"]
      - [cut]
      - [peel, "F:にんじん"]
      - [cut]                 # ? elided verb; the topic food is coded once, on the first task of its clause
      - [peel, "F:じゃがいも"]
      - [cut]
      - [marinate, "A:水", "S:5分"]
      - [trim, "F:マッシュルーム"]
      - [cut]
      - [cut, "F:にんにく"]
    dropped: [not-procedure, conditional, comment]   # heading; only action optional (あれば); ※ note
  - n: 3
    tasks:
      - [heat, "E:鍋", "A:サラダ油", "C:medium"]
      - [transfer, "F:@1|牛肉|牛すね肉"]
      - [mix, "T:トング"]     # the rolling verb is listed under mix
      - [bake, "S:しっかりと"]
      - [transfer, "U:バット"]
    dropped: [not-procedure, comment, comment, comment]   # heading; 〜とよい advice (rule 8); コツ remark; POINT line
  - n: 4
    tasks:
      - [add, "E:鍋", "A:サラダ油", "A:バター"]
      - [heat, "C:medium"]      # slightly-low medium heat is medium
      - [dissolve, "A:バター"]   # intransitive temporal clause (rule 14)
      - [add, "F:にんにく", "F:玉ねぎ"]
      # the scraping verb is not in the table: its tool attaches to the next task (rule 2b)
      - [stir_fry, "T:木べら", "S:10分", "S:じっくり"]
    dropped: [not-procedure, comment, comment]   # heading; remark; 〜とよい advice (rule 8)
  - n: 5
    tasks:
      - [add, "A:赤ワイン"]
      - [heat, "C:high"]
      - [boil]
      - [simmer, "S:2分"]
      # the scraping verb is not in the table: its tool and adverb attach to the next task
      - [dissolve, "T:木べら", "S:しっかり"]   # dissolve-into compound takes the first verb (rule 4)
      - [add, "F:@3|牛肉|牛すね肉"]
      - [add, "A:水", "F:デミグラスソース缶", "A:トマトケチャップ", "A:ウスターソース", "A:ローリエ"]  # group named by its name
      - [mix]
    dropped: [not-procedure, comment]   # heading fused with no separator; remark
  - n: 6
    tasks:
      - [boil]       # the step before ended with mix: not a restatement (rule 13)
      - [skim, "T:お玉", "S:ていねいに"]
      - [cover]
      - [simmer, "C:low", "S:1時間30分"]
      - [mix, "S:時々"]
      - [add, "A:水"]   # ? a judgement clause inside a sentence with another action is kept (rule 8); its state clause foods are not coded; the small amount is a quantity, not S
    dropped: [comment, comment, comment]   # two advice remarks; POINT line
  - n: 7
    tasks:
      # the while-simmering clause is not an operation (like the when-baking clause of puripuri-1)
      - [cut, "F:ブロッコリー"]          # divide into florets
      - [add, "A:塩", "A:熱湯"]          # relative clause: its head noun is coded here and on the main verb (rule 12)
      - [parboil, "A:熱湯", "S:2分"]
      - [drain, "U:ザル"]
      - [rest]
      - [dissolve, "E:フライパン", "A:バター", "C:medium"]
      - [add, "F:マッシュルーム"]
      - [stir_fry, "S:2分"]
      - [transfer]
    dropped: [not-procedure, comment, comment]   # heading; remark; POINT line
  - n: 8
    tasks:
      # softened clause: state
      - [add, "F:じゃがいも", "F:にんじん", "F:@7|マッシュルーム"]   # the reference comes last in the list: it names only the mushrooms
      - [simmer, "S:20分"]
    dropped: [comment, conditional, not-procedure]   # remark; judgement-dependent action only; doneness check (as puripuri-6 step 4)
  - n: 9
    tasks:
      - [cover]                # lid off
      - [heat, "C:medium"]
      - [mix, "S:ときどき"]
      - [simmer, "S:10分"]
      - [add, "A:バター"]
      - [dissolve]             # intransitive temporal clause, no subject written (rule 14)
      - [mix]                  # a one-stir verb: mix (rule 15)
      - [trim, "A:ローリエ"]
      # tasting gives no task (rule 8)
      - [season, "A:塩", "A:こしょう"]
      - [transfer, "U:器"]
      - [serve, "F:@7|ブロッコリー"]
      - [pour, "F:生クリーム"]   # optional clause inside a sentence with other actions: kept
      - [sprinkle, "F:パセリ"]
    dropped: [not-procedure, comment, comment, comment, comment, comment]   # heading; warning; serving suggestion; ※ note (two sentences); source line (rule 16)
