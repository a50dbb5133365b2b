# Gold for n06-voice-cookies.txt (webstyle13, writer n: email newsletters and voice-assistant readouts; written and
# annotated blind from the spec; CC0-1.0). Recipe data, steps `1　` (ideographic space), each opened by 「手順Nです。」
# (not-procedure, NOTES 6); timer lines (no-cooking, NOTES 7).
id: n06-voice-cookies
recipe: n06-voice-cookies.txt
steps:
  - n: 1
    dropped: [not-procedure, comment, comment]   # ? 室温に戻す: no task (webstyle12 NOTES 13, g06 1 comment); a guide
  - n: 2
    tasks:
      - [add, "U:ボウル", "A:バター|無塩バター"]
      - [mix, "T:泡立て器"]           # クリーム状になるまで: a state
      - [add, "A:砂糖", "S:2回"]      # ? 2回に分けて: a count
      - [mix]                         # ? すり混ぜる read by 混ぜる (webstyle12 NOTES 14)
    dropped: [not-procedure]
  - n: 3
    tasks:
      - [add, "F:卵黄"]
      - [mix, "S:よく"]
    dropped: [not-procedure]
  - n: 4
    tasks:
      - [mix, "F:薄力粉", "F:アーモンドパウダー"]   # ? 合わせる: mix
      - [add]                         # ? ふるい入れる (webstyle12 NOTES 12)
      - [mix, "T:ゴムべら"]           # 切るように: a simile, no cut
      - [shape]                       # ? ひとまとめにする (まとめる); 粉が見えなくなったら: a state
    dropped: [not-procedure]
  - n: 5
    tasks:
      - [wrap, "F:生地", "U:ラップ"]  # 包む
      - [rest, "E:冷蔵庫", "S:30分"]  # 休ませる
    dropped: [not-procedure, no-cooking]   # ? the timer question
  - n: 6
    tasks:
      - [heat, "E:オーブン", "C:preheat", "S:170℃"]
      - [transfer, "U:天板", "U:クッキングシート"]   # 敷く (things)
    dropped: [not-procedure]
  - n: 7
    tasks:
      - [shape, "F:生地", "T:めん棒"] # のばす; 5mmの厚さ: a size
      - [transfer, "U:型", "U:天板"]  # ? 抜く has no row: its 型 attaches to the next task (rule 5)
    dropped: [not-procedure]
  - n: 8
    tasks:
      - [bake, "E:オーブン", "S:170℃", "S:15分"]
    dropped: [not-procedure, no-cooking]   # ? the device's timer report
  - n: 9
    tasks:
      - [rest, "U:天板"]              # 冷ます; 焼き上がったら restates the bake just instructed (rule 13); 天板のまま
    dropped: [not-procedure, not-procedure]   # ? 手順9です。; すべての手順が終わりました (完成)
