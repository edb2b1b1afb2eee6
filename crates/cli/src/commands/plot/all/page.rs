//! The gallery's `index.html`: one self-contained page (no scripts, the style inline) showing each
//! figure with its title, a line saying what it shows, and the command that draws it alone.

use super::GalleryFigure;

/// The report's figures the gallery does not draw, and why.
const NOT_DRAWN: &str = "Figures 2-5, 9 and 14 of the report are drawings of the method rather than \
    results (region forming on runs, the searches for a goal's corners, the sonar's scan lines on the \
    ground, the three robots' places in the team, the leg's model and frame); the gallery does not draw them.";

/// The page showing `figures`.
pub fn index_html(figures: &[GalleryFigure]) -> String {
    let mut page = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>The CMPack'02 report's figures, from the live code</title>\n<style>\n\
         body { font-family: sans-serif; max-width: 1280px; margin: 2em auto; padding: 0 1em; color: #222; }\n\
         figure { margin: 2.5em 0; }\nimg { max-width: 100%; height: auto; border: 1px solid #ccc; }\n\
         code { background: #f3f3f3; padding: 0.1em 0.3em; overflow-wrap: anywhere; }\n</style>\n</head>\n<body>\n\
         <h1>The CMPack'02 report's figures, from the live code</h1>\n\
         <p>Made by <code>cmpack plot all</code>: each figure is drawn by the code the robots run, with the \
         default inputs of the command that draws it alone.</p>\n",
    );
    for figure in figures {
        page.push_str(&format!(
            "<figure id=\"{id}\">\n<h2>{number}: {title}</h2>\n<img src=\"{file}\" alt=\"{number}: {title}\">\n\
             <figcaption>\n<p>{shows}.</p>\n<p>Alone: <code>{alone}</code>{differs}</p>\n</figcaption>\n</figure>\n",
            id = escaped(figure.file.trim_end_matches(".png")),
            number = escaped(figure.report_figure),
            title = escaped(figure.title),
            file = escaped(figure.file),
            shows = escaped(&capitalised(figure.shows)),
            alone = escaped(figure.alone),
            differs = figure.alone_differs.map(|differs| format!(" ({})", escaped(differs))).unwrap_or_default(),
        ));
    }
    page.push_str(&format!("<p>{}</p>\n</body>\n</html>\n", escaped(NOT_DRAWN)));
    page
}

/// `text` with its first letter upper case.
fn capitalised(text: &str) -> String {
    let mut characters = text.chars();
    characters.next().map(|first| first.to_uppercase().chain(characters).collect()).unwrap_or_default()
}

/// `text` safe inside HTML text and double-quoted attributes.
fn escaped(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_page_names_every_figure_once_and_escapes_its_text() {
        let page = index_html(&super::super::FIGURES);
        for figure in &super::super::FIGURES {
            assert_eq!(page.matches(&format!("src=\"{}\"", figure.file)).count(), 1, "{}", figure.file);
        }
        assert_eq!(escaped("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
        assert_eq!(capitalised("the model"), "The model");
    }
}
