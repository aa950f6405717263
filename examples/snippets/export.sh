# A blend document as an animation for engines without the shapeblend player.
shapeblend export square-to-circle.json --to css --out morph.svg        # CSS keyframes inside an SVG
shapeblend export square-to-circle.json --to css --out morph.css        # the stylesheet alone
shapeblend export square-to-circle.json --to smil --out morph-smil.svg  # SMIL: plays with no script
shapeblend export square-to-circle.json --to lottie --easing easeInOut --out morph.json  # Lottie JSON
shapeblend export square-to-circle.json --to avd --out morph_avd.xml    # Android AnimatedVectorDrawable, one file
shapeblend export square-to-circle.json --to vectordrawable --out morph_still.xml  # its first frame
shapeblend export square-to-circle.json --to skia --out morph.ts        # React Native Skia keyframes
