//! placeholder
use proc_macro::TokenStream;
/// placeholder
#[proc_macro]
pub fn playful(_t: TokenStream) -> TokenStream { TokenStream::new() }
