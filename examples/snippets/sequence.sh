# One animation through three icons and back: a sequence of blends, then its export.
shapeblend blend weather-sunny.svg weather-night.svg weather-cloudy.svg --loop -o weather.json
shapeblend export weather.json --to css --step-durations 600,600,900 --out weather.svg
shapeblend export weather.json --to avd --out weather_avd.xml
